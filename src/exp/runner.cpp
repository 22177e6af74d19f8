#include "exp/runner.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "core/diag.hpp"
#include "core/workers.hpp"
#include "exp/progress.hpp"
#include "io/csv.hpp"
#include "io/output_dir.hpp"

namespace psim {

namespace fs = std::filesystem;

namespace {

std::string partial_header(const Plan& plan) {
  return fmt::format("# platoonsim sweep {} {:016x}\n", plan.spec.name, plan.hash);
}

// Axes whose values are tables get a label column; plain axes are already parameter columns.
std::vector<std::size_t> label_axes(const Plan& plan) {
  std::vector<std::size_t> idx;
  for (std::size_t a = 0; a < plan.axis_names.size(); ++a)
    if (!plan.kind->find_param(plan.axis_names[a])) idx.push_back(a);
  return idx;
}

std::string runs_header(const Plan& plan) {
  std::vector<std::string> cols = {"run", "case", "replicate"};
  for (std::size_t a : label_axes(plan)) cols.push_back(plan.axis_names[a]);
  for (const auto& p : plan.kind->params) cols.push_back(p.name);
  for (const auto& m : plan.kind->metrics) cols.push_back(m);
  std::ostringstream s;
  CsvWriter(s).header(cols);
  return s.str();
}

std::string csv_field(const ParamValue& v) {
  if (const auto* d = std::get_if<double>(&v)) return CsvWriter::field(*d);
  return CsvWriter::field(std::get<std::string>(v));
}

std::string run_row(const Plan& plan, const RunSpec& r, const RunOutput& out) {
  const CaseSpec& c = plan.cases[r.case_index];
  std::vector<std::string> fields = {CsvWriter::field(r.index), CsvWriter::field(r.case_index),
                                     CsvWriter::field(r.replicate)};
  for (std::size_t a : label_axes(plan)) fields.push_back(CsvWriter::field(c.labels[a]));
  for (const auto& p : plan.kind->params) fields.push_back(csv_field(c.params.at(p.name)));
  for (double m : out.metrics) fields.push_back(CsvWriter::field(m));
  return CsvWriter::line(fields);
}

// Every complete row of every rank's partial file, by run index.
std::map<std::size_t, std::string> read_partials(const fs::path& dir, const Plan& plan) {
  std::map<std::size_t, std::string> rows;
  if (!fs::is_directory(dir)) return rows;
  const std::string header = partial_header(plan);
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".csv") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    if (text.empty()) continue;
    if (text.compare(0, header.size(), header) != 0)
      throw InputError(Diagnostic{entry.path().string(), 1, 0,
                                  "this unfinished sweep was started from a different sweep file or version; "
                                  "remove " + dir.string() + " to start again",
                                  ""});
    std::size_t pos = header.size();
    while (true) {
      const std::size_t end = text.find('\n', pos);
      if (end == std::string::npos) break;  // an incomplete last row (killed mid-write) is dropped
      const std::string line = text.substr(pos, end + 1 - pos);
      pos = end + 1;
      const std::size_t comma = line.find(',');
      if (comma == std::string::npos) continue;
      const std::size_t index = std::stoul(line.substr(0, comma));
      if (index < plan.runs.size()) rows.emplace(index, line);
    }
  }
  return rows;
}

// Per run, every metric (the last m fields of its row, plain numbers; an empty field is NaN).
std::vector<std::vector<double>> metrics_of(const Plan& plan, const std::map<std::size_t, std::string>& rows) {
  const std::size_t m = plan.kind->metrics.size();
  std::vector<std::vector<double>> out(plan.runs.size(), std::vector<double>(m, std::nan("")));
  for (const auto& [index, line] : rows) {
    std::size_t end = line.size() - 1;  // the newline
    for (std::size_t k = m; k-- > 0;) {
      const std::size_t start = line.rfind(',', end - 1);
      const std::string field = line.substr(start + 1, end - start - 1);
      out[index][k] = field.empty() ? std::nan("") : std::stod(field);
      end = start;
    }
  }
  return out;
}

class PartialWriter {
 public:
  PartialWriter(const fs::path& path, const std::string& header) {
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_APPEND, 0644);
    if (fd_ < 0) throw std::runtime_error("cannot write " + path.string());
    drop_torn_row(path);
    if (::lseek(fd_, 0, SEEK_END) == 0) append(header);
  }
  ~PartialWriter() {
    if (fd_ >= 0) ::close(fd_);
  }
  // One write() per row: a kill leaves whole rows and at most one incomplete last row.
  void append(const std::string& line) {
    std::lock_guard<std::mutex> lock(mu_);
    std::size_t off = 0;
    while (off < line.size()) {
      const ssize_t n = ::write(fd_, line.data() + off, line.size() - off);
      if (n < 0) throw std::runtime_error("write failed on the sweep's partial file");
      off += static_cast<std::size_t>(n);
    }
  }

 private:
  // A kill in the middle of a write leaves a last row without its newline; the next row would
  // be appended to it. Cut the file back to its last complete line.
  void drop_torn_row(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.empty() || text.back() == '\n') return;
    const std::size_t keep = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
    if (::ftruncate(fd_, static_cast<off_t>(keep)) != 0) throw std::runtime_error("cannot repair " + path.string());
  }
  int fd_ = -1;
  std::mutex mu_;
};

std::vector<CaseSummary> write_results(const Plan& plan, const fs::path& dir, const std::map<std::size_t, std::string>& rows) {
  OutputDir out(dir);
  std::ostream& runs = out.open("runs.csv");
  runs << runs_header(plan);
  for (const auto& [index, line] : rows) runs << line;

  const std::vector<std::vector<double>> metrics = metrics_of(plan, rows);
  std::vector<double> first;
  for (const auto& run : metrics) first.push_back(run.front());
  const std::vector<CaseSummary> cases = summarize_cases(plan, first);
  std::vector<std::string> cols = {"case"};
  for (const auto& a : plan.axis_names) cols.push_back(a);
  for (const char* c : {"runs", "median", "q1", "q3", "min", "max", "mean", "equilibrium"}) cols.push_back(c);
  std::ostream& summary = out.open("summary.csv");
  CsvWriter(summary).header(cols);
  nlohmann::json j = {{"experiment", plan.spec.name},
                      {"kind", plan.kind->name},
                      {"description", plan.spec.description},
                      {"metric", plan.kind->metrics.front()},
                      {"runs", plan.runs.size()},
                      {"cases", nlohmann::json::array()}};
  for (const auto& c : cases) {
    const Summary& s = c.stats;
    std::vector<std::string> fields = {CsvWriter::field(c.spec->index)};
    nlohmann::json axes = nlohmann::json::object();
    for (std::size_t a = 0; a < plan.axis_names.size(); ++a) {
      fields.push_back(CsvWriter::field(c.spec->labels[a]));
      axes[plan.axis_names[a]] = c.spec->labels[a];
    }
    fields.push_back(CsvWriter::field(s.n));
    for (double v : {s.median, s.q1, s.q3, s.min, s.max, s.mean, c.equilibrium}) fields.push_back(CsvWriter::field(v));
    summary << CsvWriter::line(fields);
    auto num_or_null = [](double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); };
    j["cases"].push_back({{"case", c.spec->index},
                          {"axes", axes},
                          {"runs", s.n},
                          {"median", num_or_null(s.median)},
                          {"q1", num_or_null(s.q1)},
                          {"q3", num_or_null(s.q3)},
                          {"min", num_or_null(s.min)},
                          {"max", num_or_null(s.max)},
                          {"mean", num_or_null(s.mean)},
                          {"equilibrium", num_or_null(c.equilibrium)}});
  }
  out.write("summary.json", j.dump(2) + "\n");
  // every metric of every case: the mean over its runs with a 95 % confidence interval
  std::vector<std::string> mcols = {"case"};
  for (const auto& a : plan.axis_names) mcols.push_back(a);
  for (const char* c : {"metric", "runs", "mean", "sd", "ci95_low", "ci95_high", "median", "min", "max"})
    mcols.push_back(c);
  std::ostream& per_metric = out.open("summary_metrics.csv");
  CsvWriter(per_metric).header(mcols);
  for (const CaseSpec& c : plan.cases)
    for (std::size_t k = 0; k < plan.kind->metrics.size(); ++k) {
      std::vector<double> sample;
      for (std::size_t r = c.first_run; r < c.first_run + c.runs; ++r) sample.push_back(metrics[r][k]);
      const MeanInterval mi = mean_interval(sample);
      const Summary sm = summarize(finite_values(sample));
      std::vector<std::string> fields = {CsvWriter::field(c.index)};
      for (const auto& l : c.labels) fields.push_back(CsvWriter::field(l));
      fields.push_back(CsvWriter::field(plan.kind->metrics[k]));
      fields.push_back(CsvWriter::field(mi.n));
      for (double v : {mi.mean, mi.sd, mi.low, mi.high, sm.median, sm.min, sm.max}) fields.push_back(CsvWriter::field(v));
      per_metric << CsvWriter::line(fields);
    }
  out.commit();
  return cases;
}

}  // namespace

bool is_run_file(const std::string& name) {
  // NNNNNN.<output name>, as the worker below writes them
  const std::size_t dot = name.find('.');
  return dot >= 6 && name.find_first_not_of("0123456789") == dot && dot + 1 < name.size();
}

void remove_partials(const fs::path& partial) {
  clear_own_files(
      partial, [](const std::string& n) { return n.rfind("rank", 0) == 0 && fs::path(n).extension() == ".csv"; },
      "an unfinished sweep's rows");
  std::error_code ec;
  fs::remove(partial, ec);
}

std::vector<CaseSummary> summarize_cases(const Plan& plan, const std::vector<double>& metric_by_run) {
  std::vector<CaseSummary> out;
  for (const auto& c : plan.cases) {
    std::vector<double> sample;
    for (std::size_t r = c.first_run; r < c.first_run + c.runs; ++r) sample.push_back(metric_by_run[r]);
    out.push_back({&c, summarize(finite_values(sample)), plan.kind->equilibrium(c.params)});
  }
  return out;
}

SweepOutcome run_sweep(const Plan& plan, const std::string& out_dir, const RunnerOptions& opt, Communicator& comm) {
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path dir(out_dir), partial = dir / ".partial", runs_dir = dir / "runs";
  const bool saves_files = plan.spec.save_detector || plan.spec.save_trajectories || plan.spec.save_trips;

  // Directories: rank 0 prepares, everyone learns whether that worked.
  std::string problem;
  std::vector<Diagnostic> refused;  // a file there that is not ours
  if (comm.rank() == 0) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) problem = "cannot create output directory: " + ec.message();
    else if (fs::exists(partial) && !opt.resume)
      problem = "holds an unfinished sweep; rerun with --resume to finish it, or remove " + partial.string();
    if (problem.empty()) {
      try {
        if (!opt.resume) clear_own_files(runs_dir, is_run_file, "each run's files");
        fs::create_directories(partial);
        if (saves_files) fs::create_directories(runs_dir);
      } catch (const InputError& e) {
        refused = e.diagnostics();
        problem = "refused";
      }
    }
  }
  if (!comm.all(problem.empty())) {
    if (!refused.empty()) throw InputError(refused);
    throw InputError(Diagnostic{dir.string(), 0, 0, problem.empty() ? "rank 0 could not prepare it" : problem, ""});
  }

  // What is already done (any rank's rows), and this rank's share of the rest.
  const std::map<std::size_t, std::string> before = read_partials(partial, plan);
  std::vector<std::size_t> todo;
  for (const auto& r : plan.runs)
    if (!before.count(r.index) && r.index % static_cast<std::size_t>(comm.size()) == static_cast<std::size_t>(comm.rank()))
      todo.push_back(r.index);

  // Threads take runs in index order; each finished run is one row in this rank's file.
  PartialWriter writer(partial / fmt::format("rank{}.csv", comm.rank()), partial_header(plan));
  int threads = opt.threads > 0 ? opt.threads : default_threads();
  threads = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads), std::max<std::size_t>(todo.size(), 1)));
  Progress progress(plan.spec.name, todo.size(), opt.progress && comm.rank() == 0);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mu;
  auto worker = [&] {
    for (std::size_t k; !failed && (k = next++) < todo.size();) {
      try {
        const RunSpec& r = plan.runs[todo[k]];
        const RunContext ctx{plan.spec.name, r.index,     plan.spec.save_detector, plan.spec.save_trajectories,
                             r.replicate,    plan.spec.save_trips};
        const RunOutput out = plan.kind->run(plan.params_of(r), ctx);
        if (!out.files.empty()) {
          OutputDir files(runs_dir);  // the run's files appear together, or not at all
          for (const auto& [name, content] : out.files) files.write(fmt::format("{:06d}.{}", r.index, name), content);
          files.commit();
        }
        writer.append(run_row(plan, r, out));
        progress.tick();
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mu);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  progress.finish();
  if (!comm.all(!error)) {
    if (error) std::rethrow_exception(error);
    throw std::runtime_error("a run failed on another rank");
  }

  // Rank 0 merges every rank's rows into the final files, sorted by run index.
  comm.barrier();
  std::string merge_problem;
  SweepOutcome o;
  if (comm.rank() == 0) {
    const auto rows = read_partials(partial, plan);
    if (rows.size() != plan.runs.size())
      merge_problem = fmt::format("{} of {} runs are missing after the sweep", plan.runs.size() - rows.size(), plan.runs.size());
    else {
      o.cases = write_results(plan, dir, rows);
      try {
        remove_partials(partial);
      } catch (const InputError& e) {
        merge_problem = e.what();  // told to every rank, not thrown on this one alone
      }
    }
  }
  if (!comm.all(merge_problem.empty())) throw std::runtime_error(merge_problem.empty() ? "merge failed on rank 0" : merge_problem);

  o.runs_total = plan.runs.size();
  o.runs_resumed = before.size();
  o.runs_now = plan.runs.size() - before.size();
  o.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return o;
}

}  // namespace psim
