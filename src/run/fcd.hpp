// Per-vehicle output of any run (docs/outputs.md, "FCD"): every vehicle at every recorded step,
// written as SUMO's fcd.xml (read by SUMO's tools) and as columns in fcd.npz (numpy.load) with
// what a platoon study needs beyond SUMO's attributes: acceleration, gap, leader, class,
// platoon and role; plus every change of a signal's state, for time-space diagrams and the
// viewer. network.json holds the lane shapes and stop lines the positions refer to.
//
// The records are kept in blocks of rows that never move; fcd.xml is formatted and written from
// them on a thread of its own while the run goes on, fcd.npz at the end.
#pragma once
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include "net/geometry.hpp"
#include "run/observer.hpp"

namespace psim {

struct FcdOptions {
  double period = 1.0;  // s between two records, a multiple of the step
  double begin = 0.0;   // s: the window recorded
  double end = std::numeric_limits<double>::infinity();
};

// A platoon role per vehicle and record (column `role`, an index into `role_names`).
inline const std::vector<std::string> kFcdRoles = {"none", "leader", "follower", "joining", "leaving"};

// kRows consecutive records of fcd.npz's columns (docs/outputs.md).
struct FcdBlock {
  static constexpr std::size_t kRows = 1 << 15;  // about 1.8 MB: one huge page
  std::size_t size = 0;
  double t[kRows];
  float x[kRows], y[kRows], angle[kRows], pos[kRows], speed[kRows], accel[kRows], gap[kRows];
  std::int32_t vehicle[kRows], lane[kRows], leader[kRows], platoon[kRows];
  std::int16_t cls[kRows];
  std::int8_t role[kRows];
};

class FcdObserver : public Observer {
 public:
  // A vehicle's id from its trip index (>= 0) and its slot.
  using NameOf = std::function<std::string(std::int32_t trip, std::size_t slot)>;
  // `xml` (SUMO's fcd.xml) and `npz` (fcd.npz) may each be null: that file is not written.
  FcdObserver(std::ostream* xml, std::ostream* npz, NameOf name, FcdOptions opt);
  ~FcdObserver() override;
  FcdObserver(const FcdObserver&) = delete;
  FcdObserver& operator=(const FcdObserver&) = delete;
  void start(const Engine& e) override;
  void after_step(const Engine& e) override;
  void finish(const Engine& e, RunResult&) override;

 private:
  struct Frame {
    double t;
    std::size_t begin, end;                                // rows
    std::vector<std::pair<std::size_t, std::string>> ids;  // slots first seen in it, their escaped ids
  };
  void record(const Engine& e);
  void record_signals(const Engine& e);
  void write_xml();  // the XML thread: frames as they come
  void write_npz(const Engine& e);
  FcdBlock& row_block(std::size_t row);
  struct FreeBlock {
    void operator()(FcdBlock* b) const;
  };

  std::ostream* xml_;
  std::ostream* npz_;
  NameOf name_;
  FcdOptions opt_;
  std::vector<double> shape_length_;     // per lane, m
  std::vector<const char*> signal_was_;  // per signal, the state last recorded
  std::vector<std::uint8_t> named_;      // per slot: its id was handed to the XML thread
  std::vector<std::string> xml_lane_, xml_class_;  // escaped once
  std::size_t rows_ = 0;
  std::vector<double> signal_t_;
  std::vector<std::int32_t> signal_id_;
  std::vector<std::string> signal_state_;

  // Shared with the XML thread (under mu_): the blocks (their rows below a queued frame's end
  // are not written again) and the frames to write.
  std::mutex mu_;
  std::condition_variable cv_;
  std::vector<std::unique_ptr<FcdBlock, FreeBlock>> blocks_;
  std::deque<Frame> frames_;
  bool done_ = false;
  std::thread thread_;
  std::exception_ptr xml_error_;
  bool finished_ = false;
};

// network.json: the lanes with their shapes, the nodes, the signals and their stop lines.
std::string network_geometry_json(const Network& net);

}  // namespace psim
