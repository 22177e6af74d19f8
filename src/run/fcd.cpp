#include "run/fcd.hpp"

#include <fmt/format.h>
#include <sys/mman.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <nlohmann/json.hpp>
#include <utility>

#include "io/npz/npz.hpp"
#include "io/xml_file.hpp"
#include "net/geometry.hpp"

namespace psim {

namespace {

std::int8_t role_of(const Engine& e, VehicleId i) {
  const std::int32_t p = e.platoon_of(i);
  switch (e.platoon_state(i)) {
    case PlatoonState::kJoining: return 3;
    case PlatoonState::kLeaving: return 4;
    case PlatoonState::kFollower: return 2;
    case PlatoonState::kStandalone: break;
  }
  if (p < 0 || static_cast<std::size_t>(p) >= e.platoons().size()) return 0;
  const auto& m = e.platoons()[static_cast<std::size_t>(p)].members;
  return m.size() > 1 && m.front() == i ? 1 : 0;
}

// printf's "%.2f" of a float: its value times 100 is exact in a double (24 + 7 bits), so
// rounding that product to the nearest integer, ties to even, rounds as printf does.
void append_fixed2(std::string& out, float f) {
  const double q = std::nearbyint(static_cast<double>(f) * 100.0);
  if (!std::isfinite(q) || std::abs(q) > 1e15) {
    fmt::format_to(std::back_inserter(out), "{:.2f}", f);
    return;
  }
  auto n = static_cast<std::int64_t>(q);
  if (std::signbit(f)) out += '-';
  if (n < 0) n = -n;
  char digits[24];
  char* end = std::to_chars(digits, digits + sizeof digits, n / 100).ptr;
  out.append(digits, end);
  out += '.';
  out += static_cast<char>('0' + n % 100 / 10);
  out += static_cast<char>('0' + n % 10);
}

// The columns of fcd.npz, in order: name, dtype, and where a block holds them.
struct BlockColumn {
  const char* name;
  const char* dtype;
  std::size_t width;
  const void* (*data)(const FcdBlock&);
};
template <auto Member>
constexpr BlockColumn column(const char* name, const char* dtype) {
  return {name, dtype, sizeof(std::declval<const FcdBlock&>().*Member) / FcdBlock::kRows,
          [](const FcdBlock& b) -> const void* { return b.*Member; }};
}
const BlockColumn kColumns[] = {
    column<&FcdBlock::t>("t", "<f8"),           column<&FcdBlock::vehicle>("vehicle", "<i4"),
    column<&FcdBlock::lane>("lane", "<i4"),     column<&FcdBlock::x>("x", "<f4"),
    column<&FcdBlock::y>("y", "<f4"),           column<&FcdBlock::angle>("angle", "<f4"),
    column<&FcdBlock::pos>("pos", "<f4"),       column<&FcdBlock::speed>("speed", "<f4"),
    column<&FcdBlock::accel>("accel", "<f4"),   column<&FcdBlock::gap>("gap", "<f4"),
    column<&FcdBlock::leader>("leader", "<i4"), column<&FcdBlock::cls>("class", "<i2"),
    column<&FcdBlock::platoon>("platoon", "<i4"), column<&FcdBlock::role>("role", "|i1"),
};

// Blocks on huge pages where the kernel gives them (madvise), not zeroed (rows are written
// before they are read), and reused once spilled: the record costs a few page faults.
constexpr std::size_t kHugePage = std::size_t{2} << 20;
constexpr std::size_t kBlockBytes = (sizeof(FcdBlock) + kHugePage - 1) / kHugePage * kHugePage;
// Blocks in flight at most (about 30 MB): the run waits for the writer beyond that.
constexpr std::size_t kMaxLive = 16;

}  // namespace

void FcdObserver::FreeBlock::operator()(FcdBlock* b) const {
  b->~FcdBlock();
  std::free(b);
}

FcdObserver::FcdObserver(std::ostream* xml, std::ostream* npz, NameOf name, FcdOptions opt)
    : xml_(xml), npz_(npz), name_(std::move(name)), opt_(opt) {
  if (npz_) {
    std::vector<SpilledColumns::Column> cols;
    for (const BlockColumn& c : kColumns) cols.push_back({c.name, c.dtype, c.width});
    columns_ = std::make_unique<SpilledColumns>(std::move(cols));
  }
  if (xml_) *xml_ << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fcd-export>\n";
  thread_ = std::thread([this] { writer(); });
}

FcdObserver::~FcdObserver() { stop_writer(); }

void FcdObserver::stop_writer() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mu_);
    done_ = true;
  }
  work_.notify_all();
  thread_.join();
}

void FcdObserver::start(const Engine& e) {
  for (const Lane& l : e.network().lanes) shape_length_.push_back(shape_length(l));
  signal_was_.assign(e.signals().state.size(), nullptr);
  record_signals(e);
  std::lock_guard<std::mutex> lock(mu_);  // the writer reads these once the first job comes
  for (const Lane& l : e.network().lanes) xml_lane_.push_back(xml_escape(l.id));
  second_from_.assign(e.network().lanes.size(), std::numeric_limits<float>::infinity());
  xml_second_.resize(e.network().lanes.size());
  for (const SecondStage& st : e.network().second_stages) {
    second_from_[st.lane.index()] = static_cast<float>(st.from);
    xml_second_[st.lane.index()] = xml_escape(st.id);
  }
  for (const VehicleClass& c : e.classes().all()) xml_class_.push_back(xml_escape(c.name));
}

void FcdObserver::after_step(const Engine& e) {
  record_signals(e);
  const double t = e.time();
  if (t < opt_.begin - 1e-9 || t > opt_.end + 1e-9) return;
  const double k = std::round((t - opt_.begin) / opt_.period);
  if (std::abs(t - opt_.begin - k * opt_.period) > 1e-9) return;
  record(e);
}

void FcdObserver::record_signals(const Engine& e) {
  const SignalState& s = e.signals();
  for (std::size_t k = 0; k < s.state.size(); ++k) {
    if (s.state[k] == signal_was_[k]) continue;
    signal_was_[k] = s.state[k];
    signal_t_.push_back(e.time());
    signal_id_.push_back(static_cast<std::int32_t>(k));
    signal_state_.emplace_back(s.state[k]);
  }
}

FcdBlock* FcdObserver::next_block() {
  std::unique_lock<std::mutex> lock(mu_);
  room_.wait(lock, [&] { return live_.size() < kMaxLive || error_; });
  if (error_) std::rethrow_exception(error_);
  FcdBlock* b = nullptr;
  if (!free_.empty()) {
    b = free_.back();
    free_.pop_back();
  } else {
    void* mem = std::aligned_alloc(kHugePage, kBlockBytes);
    if (!mem) throw std::bad_alloc();
    ::madvise(mem, kBlockBytes, MADV_HUGEPAGE);
    b = new (mem) FcdBlock;
    owned_.emplace_back(b);
  }
  b->size = 0;
  live_.emplace_back(rows_ / FcdBlock::kRows, b);
  return b;
}

void FcdObserver::record(const Engine& e) {
  const VehicleTable& vt = e.vehicles();
  const Network& net = e.network();
  Job job;
  job.t = e.time();
  job.begin = rows_;
  if (named_.size() < vt.size()) named_.resize(vt.size(), 0);
  if (!current_) current_ = next_block();
  // in the order of the vehicles' keys, each named by its key (its slot, unless the run
  // renumbers the slots: sim/renumber.cpp)
  for (std::size_t key = 0; key < vt.size(); ++key) {
    const std::size_t n = vt.slot_of_key[key].index();
    if (!vt.active[n]) continue;
    if (current_->size == FcdBlock::kRows) {
      filled_.push_back(current_);
      current_ = next_block();
    }
    FcdBlock& b = *current_;
    const LaneId l = vt.lane[n];
    const MapPose p = pose_on(net.lane(l), vt.x[n], shape_length_[l.index()]);
    const VehicleId i(static_cast<std::int32_t>(n));
    const std::size_t r = b.size++;
    b.t[r] = job.t;
    b.x[r] = static_cast<float>(p.x);
    b.y[r] = static_cast<float>(p.y);
    b.angle[r] = static_cast<float>(p.angle);
    b.pos[r] = static_cast<float>(vt.x[n]);
    b.speed[r] = static_cast<float>(vt.v[n]);
    b.accel[r] = static_cast<float>(vt.a[n]);
    b.gap[r] = std::isfinite(vt.gap[n]) ? static_cast<float>(vt.gap[n]) : std::nanf("");
    b.vehicle[r] = static_cast<std::int32_t>(key);
    b.lane[r] = l.value;
    b.leader[r] = vt.leader[n].valid() ? vt.key[vt.leader[n].index()] : -1;
    b.cls[r] = static_cast<std::int16_t>(vt.cls[n].value);
    b.platoon[r] = vt.plat_id[n];
    b.role[r] = role_of(e, i);
    ++rows_;
    if (xml_ && !named_[key]) {
      named_[key] = 1;
      job.ids.emplace_back(key, xml_escape(id_of(vt, n)));
    }
  }
  job.end = rows_;
  // the record's XML first, then the blocks it filled (its XML reads them)
  if (xml_) push(std::move(job));
  for (FcdBlock* f : filled_) {
    Job spill_job;
    spill_job.block = f;
    push(std::move(spill_job));
  }
  filled_.clear();
}

// A vehicle's id: from the demand for a trip, its slot for a vehicle placed at t = 0.
std::string FcdObserver::id_of(const VehicleTable& vt, std::size_t n) const {
  return vt.trip[n] >= 0 ? name_(vt.trip[n], n) : std::to_string(vt.key[n]);
}

void FcdObserver::push(Job job) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    jobs_.push_back(std::move(job));
  }
  work_.notify_one();
}

void FcdObserver::writer() {
  std::vector<std::string> ids;
  std::string buf;
  try {
    for (;;) {
      Job job;
      {
        std::unique_lock<std::mutex> lock(mu_);
        work_.wait(lock, [&] { return done_ || !jobs_.empty(); });
        if (jobs_.empty()) return;
        job = std::move(jobs_.front());
        jobs_.pop_front();
      }
      if (!job.block) {
        write_xml(job, ids, buf);
        continue;
      }
      if (columns_) spill(*job.block);
      {
        std::lock_guard<std::mutex> lock(mu_);
        live_.pop_front();  // blocks are spilled in the order they were filled
        free_.push_back(job.block);
      }
      room_.notify_one();
    }
  } catch (...) {
    std::lock_guard<std::mutex> lock(mu_);
    error_ = std::current_exception();
    room_.notify_all();
  }
}

void FcdObserver::spill(const FcdBlock& b) {
  for (std::size_t k = 0; k < std::size(kColumns); ++k) columns_->append(k, kColumns[k].data(b), b.size);
}

// SUMO's <timestep> and <vehicle> elements, the numbers as printf's %.2f.
void FcdObserver::write_xml(const Job& job, std::vector<std::string>& ids, std::string& buf) {
  for (const auto& [slot, id] : job.ids) {
    if (ids.size() <= slot) ids.resize(slot + 1);
    ids[slot] = id;
  }
  // the blocks of the record's rows: live until their spill job, which comes after this one
  std::vector<const FcdBlock*> blocks;
  {
    std::lock_guard<std::mutex> lock(mu_);
    const std::size_t first = job.begin / FcdBlock::kRows;
    for (const auto& [seq, b] : live_)
      if (seq >= first && job.end > job.begin && seq <= (job.end - 1) / FcdBlock::kRows) blocks.push_back(b);
  }
  auto num = [&](const char* attr, float v) {
    buf += attr;
    append_fixed2(buf, v);
    buf += '"';
  };
  buf.clear();
  fmt::format_to(std::back_inserter(buf), "    <timestep time=\"{:.2f}\">\n", job.t);
  for (std::size_t row = job.begin; row < job.end; ++row) {
    const FcdBlock& b = *blocks[row / FcdBlock::kRows - job.begin / FcdBlock::kRows];
    const std::size_t r = row % FcdBlock::kRows;
    buf += "        <vehicle id=\"";
    buf += ids[static_cast<std::size_t>(b.vehicle[r])];
    num("\" x=\"", b.x[r]);
    num(" y=\"", b.y[r]);
    num(" angle=\"", b.angle[r]);
    buf += " type=\"";
    buf += xml_class_[static_cast<std::size_t>(b.cls[r])];
    num("\" speed=\"", b.speed[r]);
    // beyond an internal junction, on SUMO's second internal lane
    const auto lane = static_cast<std::size_t>(b.lane[r]);
    const bool second = b.pos[r] > second_from_[lane];
    num(" pos=\"", second ? b.pos[r] - second_from_[lane] : b.pos[r]);
    buf += " lane=\"";
    buf += second ? xml_second_[lane] : xml_lane_[lane];
    buf += "\" slope=\"0.00\"/>\n";
  }
  buf += "    </timestep>\n";
  xml_->write(buf.data(), static_cast<std::streamsize>(buf.size()));
}

void FcdObserver::finish(const Engine& e, RunResult&) {
  if (finished_) return;
  finished_ = true;
  if (current_) {  // the last block, partly filled
    Job last;
    last.block = current_;
    push(std::move(last));
    current_ = nullptr;
  }
  stop_writer();
  if (error_) std::rethrow_exception(error_);
  if (xml_) *xml_ << "</fcd-export>\n";
  if (npz_) write_npz(e);
}

void FcdObserver::write_npz(const Engine& e) {
  // the tables the index columns refer to
  const VehicleTable& vt = e.vehicles();
  std::vector<std::string> ids, lanes, classes, signals;
  for (std::size_t key = 0; key < vt.size(); ++key) ids.push_back(id_of(vt, vt.slot_of_key[key].index()));
  for (const Lane& l : e.network().lanes) lanes.push_back(l.id);
  for (const VehicleClass& c : e.classes().all()) classes.push_back(c.name);
  for (const SignalProgram& s : e.network().signals) signals.push_back(s.id);
  NpzWriter w(*npz_);
  columns_->write_to(w);
  w.add("vehicle_ids", ids);
  w.add("lane_ids", lanes);
  w.add("class_names", classes);
  w.add("role_names", kFcdRoles);
  w.add("signal_ids", signals);
  w.add("signal_t", signal_t_);
  w.add("signal_id", signal_id_);
  w.add("signal_state", signal_state_);
  w.add("period", std::vector<double>{opt_.period});
  std::vector<float> lengths;
  for (const VehicleClass& c : e.classes().all()) lengths.push_back(static_cast<float>(c.length));
  w.add("class_length", lengths);
  w.finish();
}

std::string network_geometry_json(const Network& net) {
  nlohmann::json lanes = nlohmann::json::array(), nodes = nlohmann::json::array(), signals = nlohmann::json::array(),
                 stops = nlohmann::json::array();
  for (const Lane& l : net.lanes) {
    nlohmann::json shape = nlohmann::json::array();
    for (const Point& p : l.shape) shape.push_back({std::round(p.x * 100) / 100, std::round(p.y * 100) / 100});
    lanes.push_back({{"id", l.id},
                     {"link", net.link(l.link).id},
                     {"internal", net.link(l.link).internal},
                     {"length", l.length},
                     {"speed", l.speed_limit},
                     {"shape", std::move(shape)}});
  }
  // a junction lane's ends: the lane it comes from and the lane it leads to
  for (const Connection& c : net.connections)
    if (c.via.valid()) {
      lanes[c.via.index()]["from"] = c.from.value;
      lanes[c.via.index()]["to"] = c.to.value;
    }
  for (const Node& n : net.nodes) nodes.push_back({{"id", n.id}, {"x", n.x}, {"y", n.y}});
  for (const SignalProgram& s : net.signals) signals.push_back(s.id);
  for (const Connection& c : net.connections)
    if (c.stop)
      stops.push_back({{"lane", c.from.value}, {"to", c.to.value}, {"signal", c.stop->signal.value},
                       {"link_index", c.stop->link_index}});
  return nlohmann::json({{"lanes", lanes}, {"nodes", nodes}, {"signals", signals}, {"stop_lines", stops}}).dump() + "\n";
}

}  // namespace psim
