// platoonsim models: the model registry, presets and vehicle classes.
#include <fmt/format.h>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "exp/discharge_outputs.hpp"
#include "model/cf/registry.hpp"

namespace psim::app {

namespace {

struct ModelsOptions {
  ClassOptions classes;
  bool json = false;
};

int run(const ModelsOptions& o) {
  const ClassTable classes = o.classes.build();
  if (o.json) {
    nlohmann::json j;
    for (const auto& m : model_registry()) {
      nlohmann::json params = nlohmann::json::array();
      for (const auto& p : m.params)
        params.push_back({{"name", p.name}, {"unit", p.unit}, {"default", p.def}, {"range", range_text(p)},
                          {"help", p.help}});
      j["models"].push_back({{"name", m.name},
                             {"description", m.description},
                             {"kind", m.kind == ModelKind::kAcceleration ? "acceleration" : "next-speed"},
                             {"params", params}});
    }
    for (const auto& p : preset_registry()) j["presets"].push_back({{"name", p.name}, {"description", p.description}});
    j["classes"] = classes_json(classes);
    j["preset"] = o.classes.preset;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << "Car-following models\n";
  for (const auto& m : model_registry()) {
    std::cout << fmt::format("\n{}  ({}) - {}\n", m.name,
                             m.kind == ModelKind::kAcceleration ? "acceleration" : "next speed", m.description);
    std::cout << fmt::format("  {:<8} {:<6} {:>8}  {:<12} {}\n", "param", "unit", "default", "range", "meaning");
    for (const auto& p : m.params)
      std::cout << fmt::format("  {:<8} {:<6} {:>8g}  {:<12} {}\n", p.name, p.unit, p.def, range_text(p), p.help);
  }
  std::cout << "\nPresets (applied to every class whose model has the parameters)\n";
  for (const auto& p : preset_registry()) std::cout << fmt::format("  {:<14} {}\n", p.name, p.description);
  std::cout << fmt::format("\nVehicle classes (preset {})\n", o.classes.preset);
  for (const auto& c : classes.all()) {
    std::cout << fmt::format("  {:<9} [{}] model {}, length {} m{}{}\n", c.name, c.letter, c.model_name, c.length,
                             c.cooperative ? ", cooperative" : "",
                             c.standalone.valid() ? ", behind a non-cooperative leader: " + classes[c.standalone].name
                                                  : "");
    std::string params;
    for (const auto& [k, v] : c.params) params += fmt::format(" {}={:g}", k, v);
    std::cout << "           " << params << "\n";
  }
  return 0;
}

}  // namespace

Handler setup_models(CLI::App& sub) {
  auto o = std::make_shared<ModelsOptions>();
  o->classes.add_to(sub);
  sub.add_flag("--json", o->json, "print one JSON object");
  return [o] { return run(*o); };
}

}  // namespace psim::app
