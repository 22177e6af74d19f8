// Per-vehicle output of any run (docs/outputs.md, "FCD"): every vehicle at every recorded step,
// written as SUMO's fcd.xml (read by SUMO's tools) and as columns in fcd.npz (numpy.load) with
// what a platoon study needs beyond SUMO's attributes: acceleration, gap, leader, class,
// platoon and role; plus every change of a signal's state, for time-space diagrams and the
// viewer. network.json holds the lane shapes and stop lines the positions refer to.
//
// The run's thread fills blocks of rows; a writer thread formats fcd.xml from them and appends
// their columns to temporary files (io/npz/spilled_columns.hpp), then hands them back. Memory
// stays at a few blocks however long the record; fcd.npz is assembled at the end.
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

#include "io/npz/spilled_columns.hpp"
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
  struct FreeBlock {
    void operator()(FcdBlock* b) const;
  };
  using BlockPtr = std::unique_ptr<FcdBlock, FreeBlock>;
  // The writer's work, in order: a record's XML (rows [begin, end), ids of the slots first seen
  // in it), or a full block to spill and hand back.
  struct Job {
    double t = 0.0;
    std::size_t begin = 0, end = 0;
    std::vector<std::pair<std::size_t, std::string>> ids;
    FcdBlock* block = nullptr;  // not null: spill this block
  };
  void record(const Engine& e);
  void record_signals(const Engine& e);
  FcdBlock* next_block();     // the run's thread: a fresh block for the next rows
  void writer();              // the writer thread
  void write_xml(const Job& job, std::vector<std::string>& ids, std::string& buf);
  void spill(const FcdBlock& b);
  void push(Job job);
  std::string id_of(const VehicleTable& vt, std::size_t n) const;
  void stop_writer();
  void write_npz(const Engine& e);

  std::ostream* xml_;
  std::ostream* npz_;
  NameOf name_;
  FcdOptions opt_;
  std::unique_ptr<SpilledColumns> columns_;
  std::vector<double> shape_length_;     // per lane, m
  std::vector<const char*> signal_was_;  // per signal, the state last recorded
  std::vector<std::uint8_t> named_;      // per key: its id was handed to the writer
  std::vector<std::string> xml_lane_, xml_class_;  // escaped once
  // per lane: where the second of SUMO's internal lanes it holds begins (inf: none), and that
  // lane's escaped id (fcd.xml names positions beyond it there, as SUMO does)
  std::vector<float> second_from_;
  std::vector<std::string> xml_second_;
  std::vector<double> signal_t_;
  std::vector<std::int32_t> signal_id_;
  std::vector<std::string> signal_state_;
  std::size_t rows_ = 0;
  FcdBlock* current_ = nullptr;         // the block rows go to (the run's thread)
  std::vector<FcdBlock*> filled_;       // full, to be spilled after the record that ends in them

  // Shared with the writer (under mu_): the blocks by their sequence number (row / kRows),
  // those handed back, the jobs.
  std::mutex mu_;
  std::condition_variable work_, room_;
  std::vector<BlockPtr> owned_;
  std::vector<FcdBlock*> free_;
  std::deque<std::pair<std::size_t, FcdBlock*>> live_;  // (sequence number, block), in order
  std::deque<Job> jobs_;
  bool done_ = false;
  std::exception_ptr error_;
  std::thread thread_;
  bool finished_ = false;
};

// network.json: the lanes with their shapes, the nodes, the signals and their stop lines.
std::string network_geometry_json(const Network& net);

}  // namespace psim
