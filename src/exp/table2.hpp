// The paper's Table 2 (SPEC section 3): vehicles per minute through the stop bar, all
// ordinary vehicles, a_max in {0.8, 1.5, 2.5}, free road and red light at 300 m.
#pragma once
#include <ostream>
#include <string>
#include <vector>

#include "exp/equilibrium_table.hpp"

namespace psim {

struct Table2Row {
  std::string preset;
  double a_max;        // m/s^2
  std::string downstream;
  int count;           // ours
  int paper;           // the paper's Table 2
};

// The paper's published counts.
int table2_paper_value(double a_max, const std::string& downstream);

std::vector<Table2Row> table2(const std::string& preset);
void write_table2_csv(std::ostream& out, const std::vector<Table2Row>& rows);
std::string table2_markdown(const std::vector<Table2Row>& rows);
std::string equilibrium_markdown(const EquilibriumTable& t);

}  // namespace psim
