// Diagnostics for bad input (exit status 2) and invariant violations (exit status 1).
// Input problems are collected as Diagnostic{file, line, col, message, hint} and
// printed ninja-style: "file:line: error: message".
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace psim {

struct Diagnostic {
  std::string file;  // input file, or "" for command-line flags
  int line = 0;      // 1-based, 0 = unknown
  int col = 0;       // 1-based, 0 = unknown
  std::string message;
  std::string hint;  // e.g. "did you mean 'tau'?"
};

std::string format_diagnostic(const Diagnostic& d, const char* severity = "error");

// Bad input: a file, a flag or a parameter. Carries every problem found.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diags);
  explicit InputError(Diagnostic d) : InputError(std::vector<Diagnostic>{std::move(d)}) {}
  explicit InputError(const std::string& message) : InputError(Diagnostic{"", 0, 0, message, ""}) {}
  const std::vector<Diagnostic>& diagnostics() const { return diags_; }

 private:
  std::vector<Diagnostic> diags_;
};

// Collects diagnostics during validation; throws them all at once.
class DiagnosticSink {
 public:
  void error(Diagnostic d) { diags_.push_back(std::move(d)); }
  bool empty() const { return diags_.empty(); }
  // Another sink's diagnostics after this one's, as if they had been recorded here.
  void append(DiagnosticSink&& other);
  void throw_if_any() const {
    if (!diags_.empty()) throw InputError(diags_);
  }
  // One diagnostic per place (file and line): the first, with how many more there were. An
  // element read many times (a flow's vehicles) gives one line, not one per vehicle.
  void collapse_repeats();

 private:
  std::vector<Diagnostic> diags_;
};

// Warnings about input that is read but not simulated as written (docs/sumo.md, "What is not
// simulated"). Each kind is reported once, with the place of its first occurrence and the
// number of occurrences, so that a file with a thousand bus stops gives one line.
class WarningLog {
 public:
  struct Entry {
    std::string kind;
    Diagnostic first;
    std::size_t count = 0;
  };
  void warn(const std::string& kind, Diagnostic d);
  // Another log's warnings after this one's, as if they had been warned here.
  void merge(WarningLog&& other);
  const std::vector<Entry>& entries() const { return entries_; }
  // "file:line: warning: message" per kind, with "(N times)" when it occurred more than once.
  std::string format() const;

 private:
  void add(Entry e);  // its count to the entry of its kind, or a new entry at the end
  std::vector<Entry> entries_;
};

// A simulation invariant broke (collision, negative speed, NaN): the run stops.
class InvariantViolation : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Internal programming errors (never bad input).
[[noreturn]] void assert_fail(const char* expr, const char* file, int line, const std::string& msg);

#define PSIM_ASSERT(cond, msg)                                              \
  do {                                                                      \
    if (!(cond)) ::psim::assert_fail(#cond, __FILE__, __LINE__, (msg));     \
  } while (0)

// "did you mean" suggestion by edit distance among candidates ("" if none is close).
std::string closest_name(const std::string& name, const std::vector<std::string>& candidates);

// "unknown X 'name'" diagnostic text with the valid names and a suggestion.
Diagnostic unknown_name(const std::string& what, const std::string& name,
                        const std::vector<std::string>& valid);

}  // namespace psim
