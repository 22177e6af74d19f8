// Which class each vehicle of a run has (docs/classes.md, "Class mixes"). A class mix has two
// groups: the base classes (ordinary cars, trucks) and the equipped classes (ACC, CACC), with
// weights, and the share of vehicles that are equipped. A vehicle draws u and w in [0, 1)
// once: it is equipped when 100 u < share, and takes the class of its group that w picks by
// the weights. Equipment is therefore nested across shares for every class: a vehicle equipped
// at one share is equipped, with the same class, at every larger share, and every share has
// the same vehicles at the same times.
#pragma once
#include <string>
#include <vector>

#include "model/vehicle_class.hpp"

namespace psim {

struct ClassShare {
  ClassId cls;
  double weight = 1.0;  // relative within its group
};

struct ClassMix {
  std::vector<ClassShare> base;      // at least one class
  std::vector<ClassShare> equipped;  // none: nobody is equipped
  double share = 0.0;                // % equipped
  bool own_share = false;            // the share was given for this mix (a demand row's): a run's --share keeps it
  bool fixed = false;                // never equipped, whatever the run asks (SUMO buses, trucks)
};

struct ClassChoice {
  ClassId cls;
  bool equipped = false;
};

ClassChoice choose_class(const ClassMix& mix, double u, double w);

// What a run asks for instead of the scenario's equipment (run --share, --equipped).
struct EquipmentRequest {
  double share = -1.0;                // %, < 0: the scenario's
  std::vector<ClassShare> equipped;   // empty: the scenario's
  std::string text;                   // the equipped classes as given ("cacc", "acc=1,cacc=1")
};

// The mix a run uses: the request's share (unless the mix has its own) and equipped classes.
ClassMix apply(const ClassMix& mix, const EquipmentRequest& request);

// "cacc" or "acc=1,cacc=3": the equipped classes and their weights, names checked against the
// table; problems are InputError messages that start with `where` (e.g. "--equipped").
std::vector<ClassShare> parse_class_shares(const std::string& text, const ClassTable& classes,
                                           const std::string& where);

}  // namespace psim
