// platoonsim reproduce: the paper's Section 3 (Table 2 under both presets) and the
// equilibrium table, with the paper's numbers beside ours.
#include <fmt/format.h>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "exp/equilibrium_table.hpp"
#include "exp/table2.hpp"
#include "io/output_dir.hpp"

namespace psim::app {

namespace {

struct ReproduceOptions {
  std::string out = "results";
};

int run(const ReproduceOptions& o) {
  OutputDir out(o.out);
  std::vector<Table2Row> rows;
  for (const auto& preset : {"paper-table", "paper-printed"}) {
    auto part = table2(preset);
    rows.insert(rows.end(), part.begin(), part.end());
  }
  write_table2_csv(out.open("table2.csv"), rows);

  std::vector<VehicleClassSpec> specs = default_class_specs();
  const ClassTable classes = build_class_table(specs, "paper-table");
  const EquilibriumTable eq = equilibrium_table(classes, 300.0, 1, 0.05);
  write_csv(out.open("equilibrium_classes.csv"), out.open("equilibrium_curves.csv"), eq);
  const std::string report = table2_markdown(rows) + "\n" + equilibrium_markdown(eq);
  out.write("report.md", report);
  out.commit();
  std::cout << report << "\nwrote " << o.out << "/{table2.csv,equilibrium_classes.csv,equilibrium_curves.csv,report.md}\n";
  return 0;
}

}  // namespace

Handler setup_reproduce(CLI::App& sub) {
  auto o = std::make_shared<ReproduceOptions>();
  sub.add_option("--out", o->out, "output directory (results)");
  return [o] { return run(*o); };
}

}  // namespace psim::app
