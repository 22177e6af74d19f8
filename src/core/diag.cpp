#include "core/diag.hpp"

#include <algorithm>
#include <sstream>

namespace psim {

std::string format_diagnostic(const Diagnostic& d, const char* severity) {
  std::ostringstream out;
  if (!d.file.empty()) {
    out << d.file;
    if (d.line > 0) out << ':' << d.line;
    if (d.col > 0) out << ':' << d.col;
    out << ": ";
  }
  out << severity << ": " << d.message;
  if (!d.hint.empty()) out << " (" << d.hint << ")";
  return out.str();
}

static std::string join_messages(const std::vector<Diagnostic>& diags) {
  std::string s;
  for (const auto& d : diags) {
    if (!s.empty()) s += '\n';
    s += format_diagnostic(d);
  }
  return s;
}

InputError::InputError(std::vector<Diagnostic> diags)
    : std::runtime_error(join_messages(diags)), diags_(std::move(diags)) {}

void DiagnosticSink::append(DiagnosticSink&& other) {
  for (Diagnostic& d : other.diags_) diags_.push_back(std::move(d));
  other.diags_.clear();
}

void DiagnosticSink::collapse_repeats() {
  std::vector<Diagnostic> kept;
  std::vector<std::size_t> more;
  for (auto& d : diags_) {
    const auto same = std::find_if(kept.begin(), kept.end(), [&](const Diagnostic& k) {
      return d.line > 0 && k.file == d.file && k.line == d.line;
    });
    if (same == kept.end()) {
      kept.push_back(std::move(d));
      more.push_back(0);
    } else {
      ++more[static_cast<std::size_t>(same - kept.begin())];
    }
  }
  for (std::size_t k = 0; k < kept.size(); ++k)
    if (more[k] > 0) kept[k].message += " (and " + std::to_string(more[k]) + " more errors at this line)";
  diags_ = std::move(kept);
}

void assert_fail(const char* expr, const char* file, int line, const std::string& msg) {
  std::ostringstream out;
  out << file << ':' << line << ": internal error: assertion '" << expr << "' failed: " << msg;
  throw std::logic_error(out.str());
}

static std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string closest_name(const std::string& name, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = name.size() / 2 + 2;  // only suggest reasonably close names
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(name, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

Diagnostic unknown_name(const std::string& what, const std::string& name,
                        const std::vector<std::string>& valid) {
  std::string list;
  for (const auto& v : valid) list += (list.empty() ? "" : ", ") + v;
  Diagnostic d{"", 0, 0, "unknown " + what + " '" + name + "'; valid: " + list, ""};
  const std::string near = closest_name(name, valid);
  if (!near.empty()) d.hint = "did you mean '" + near + "'?";
  return d;
}

void WarningLog::warn(const std::string& kind, Diagnostic d) { add({kind, std::move(d), 1}); }

void WarningLog::merge(WarningLog&& other) {
  for (Entry& o : other.entries_) add(std::move(o));
  other.entries_.clear();
}

void WarningLog::add(Entry e) {
  const auto same = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& x) { return x.kind == e.kind; });
  if (same != entries_.end())
    same->count += e.count;
  else
    entries_.push_back(std::move(e));
}

std::string WarningLog::format() const {
  std::string out;
  for (const Entry& e : entries_) {
    out += format_diagnostic(e.first, "warning");
    if (e.count > 1) out += " (" + std::to_string(e.count) + " times)";
    out += "\n";
  }
  return out;
}

}  // namespace psim
