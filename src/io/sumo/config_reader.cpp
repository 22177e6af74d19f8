#include "io/sumo/config_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <sstream>

#include "core/limits.hpp"
#include "io/xml_file.hpp"

namespace psim {

namespace {

std::vector<std::string> file_list(const std::string& s) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, ',')) {
    const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    if (b != std::string::npos) out.push_back(item.substr(b, e - b + 1));
  }
  return out;
}

}  // namespace

SumoConfig read_sumo_config(const std::string& path, WarningLog& warnings) {
  const XmlFile f(path);
  DiagnosticSink sink;
  SumoConfig c;
  c.file = path;
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  auto resolve = [&](const std::string& p) { return (dir / p).lexically_normal().string(); };
  // options that change results and are not simulated as SUMO would
  const std::vector<std::string> not_simulated = {"lateral-resolution", "ignore-junction-blocker", "collision.action",
                                                  "time-to-impatience", "max-depart-delay", "scale",
                                                  "default.speeddev", "default.action-step-length"};
  for (pugi::xml_node section : f.root().children()) {
    for (pugi::xml_node o : section.children()) {
      const std::string key = o.name();
      const pugi::xml_attribute v = o.attribute("value");
      if (v.empty()) continue;
      const std::string value = v.value();
      XmlAttrs a(f, o, sink);
      auto existing = [&](const std::string& p) {
        const std::string r = resolve(p);
        std::error_code ec;
        const auto type = std::filesystem::status(r, ec).type();
        if (type != std::filesystem::file_type::regular)
          sink.error(f.at(o, fmt::format("{}: file '{}' {}", key, r,
                                         type == std::filesystem::file_type::not_found ? "does not exist"
                                         : ec                                          ? ec.message()
                                                                                       : "is not a regular file")));
        return r;
      };
      auto files = [&](std::vector<std::string>& into) {
        for (const std::string& p : file_list(value)) into.push_back(existing(p));
      };
      if (key == "net-file") c.net = existing(value);
      else if (key == "route-files") files(c.routes);
      else if (key == "additional-files") files(c.additionals);
      else if (key == "begin") c.begin = a.num("value");
      else if (key == "end") c.end = a.num("value");
      else if (key == "step-length") c.step_length = a.num("value");
      else if (key == "seed") {
        const double seed = a.num("value");
        if (!(seed >= 0.0 && seed <= static_cast<double>(kMaxSeed) && seed == std::floor(seed)))
          sink.error(f.at(o, fmt::format("seed {} must be a whole number in [0, {}]", value, kMaxSeed)));
        else c.seed = static_cast<std::uint64_t>(seed);
      }
      else if (key == "time-to-teleport") c.time_to_teleport = a.num("value");
      else if (key == "tls.yellow.min-decel") {
        c.yellow_min_decel = a.num("value");
        if (!(c.yellow_min_decel >= 0.0))
          sink.error(f.at(o, fmt::format("tls.yellow.min-decel {} must be >= 0", c.yellow_min_decel)));
      }
      else if (key == "step-method.ballistic" && (value == "true" || value == "1" || value == "on" || value == "yes"))
        warnings.warn("option " + key,
                      f.at(o, "option 'step-method.ballistic' is not followed: Krauss vehicles move by SUMO's default "
                              "Euler update (x += v(t+dt) dt), the other models by the ballistic one"));
      else if (std::find(not_simulated.begin(), not_simulated.end(), key) != not_simulated.end())
        warnings.warn("option " + key, f.at(o, fmt::format("option '{}' is not simulated", key)));
      else if (std::string(section.name()) == "output")
        warnings.warn("option " + key,
                      f.at(o, fmt::format("option '{}' ('{}') is not written there: platoonsim writes its outputs into "
                                          "the --out folder (tripinfo.xml, and with --fcd fcd.xml; docs/outputs.md)",
                                          key, value)));
    }
  }
  if (c.net.empty()) sink.error(f.at(f.root(), "the configuration names no net-file"));
  if (const std::string e = step_length_error("step-length", c.step_length, 10.0); !e.empty())
    sink.error(f.at(f.root(), e));
  else if (c.end >= 0.0)
    if (const std::string e = step_count_error(fmt::format("begin {} s to end {} s", c.begin, c.end), c.end - c.begin,
                                               c.step_length);
        !e.empty())
      sink.error(f.at(f.root(), e));
  if (c.end >= 0.0 && !(c.end > c.begin))
    sink.error(f.at(f.root(), fmt::format("end {} must be after begin {}", c.end, c.begin)));
  sink.throw_if_any();
  return c;
}

}  // namespace psim
