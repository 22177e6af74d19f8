// Outputs of the queue-discharge experiment: the JSON summary (count, preset and every
// parameter used) and the CSV files behind the paper's Figures 2-3 (docs/outputs.md).
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "exp/queue_discharge.hpp"
#include "io/output_dir.hpp"

namespace psim {

// Every value a class uses, as {class: {model, length, cooperative, standalone, params}}.
nlohmann::json classes_json(const ClassTable& classes);

nlohmann::json discharge_json(const DischargeConfig& cfg, const ClassTable& classes, const std::string& preset,
                              const DischargeResult& r);

// detector.csv: t,vehicle,class,headway,flow,gap,speed,accel (one row per crossing)
void write_detector_csv(std::ostream& out, const ClassTable& classes, const DischargeResult& r);
// trajectories.csv: t,vehicle,class,x,v,a (every vehicle, every step)
void write_trajectories_csv(std::ostream& out, const ClassTable& classes, const DischargeResult& r);

}  // namespace psim
