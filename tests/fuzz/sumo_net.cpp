// Fuzz target: a SUMO network file (.net.xml), read into a network.
#include "fuzz_target.hpp"
#include "io/sumo/net_reader.hpp"
#include "io/xml_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace psim;
  fuzz::expect_clean([&] {
    WarningLog warnings;
    read_sumo_net(XmlFile(fuzz::write_input("in.net.xml", data, size)), warnings);
  });
  return 0;
}
