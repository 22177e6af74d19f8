// Phase 2, signals (docs/sumo.md, "Actuated signals"). A fixed-time program's state is a
// function of t (its cycle from its offset). An actuated program (SUMO's gap control) runs
// its phases in order: each lasts its minDur; then, while it is a green phase short of its
// maxDur, it is extended whenever one of its detectors was passed less than max-gap seconds
// ago (or is occupied), to max(detector-gap - that gap, one step) more, the phase's total
// rounded up to whole seconds; otherwise the next phase begins.
#include <algorithm>
#include <cmath>
#include <limits>
#include <fmt/format.h>

#include "core/diag.hpp"

#include "sim/phases.hpp"

namespace psim {

namespace {

// Steps that cover `seconds` (at least one).
Step steps(double seconds, double dt) {
  return std::max<Step>(1, static_cast<Step>(std::ceil(seconds / dt - 1e-9)));
}

// Seconds since a vehicle last was on detector d at t: 0 while one stands on it.
double since_detection(const SimModel& m, const StepContext& ctx, const LaneState& lanes, const VehicleTable& veh,
                       const DetectorLog& log, DetectorId d) {
  const Detector& det = m.net.detectors[d.index()];
  for (VehicleId i : lanes.of(det.lane)) {
    const std::size_t n = i.index();
    if (veh.x[n] < det.pos) break;  // front first: the rest are behind it
    if (veh.x[n] - veh.length[n] <= det.pos) return 0.0;
  }
  return std::max(0.0, ctx.t() - log.last_clear_t[d.index()]);
}

}  // namespace

void start_signals(const SimModel& m, const StepContext& ctx, SignalState& signals) {
  const std::size_t n = m.net.signals.size();
  signals.state.resize(n);
  signals.phase.assign(n, 0);
  signals.since.assign(n, 0);
  signals.next_check.assign(n, 0);
  signals.switched.assign(n, 0);
  for (std::size_t s = 0; s < n; ++s) {
    const SignalProgram& p = m.net.signals[s];
    if (!p.actuated) continue;
    // where a fixed-time run of its durations from its offset would be at t = 0
    double tc = 0.0;
    const std::size_t k = p.phase_index_at(0.0, &tc);
    signals.phase[s] = static_cast<std::int32_t>(k);
    signals.since[s] = -static_cast<Step>(std::llround(tc / ctx.dt));
    signals.next_check[s] = signals.since[s] + steps(p.phases[k].min(), ctx.dt);
  }
  for (std::size_t s = 0; s < n; ++s) {
    const SignalProgram& p = m.net.signals[s];
    if (!p.actuated) signals.phase[s] = static_cast<std::int32_t>(p.phase_index_at(fixed_time_shown(m.cfg, ctx.t())));
    signals.state[s] = p.phases[static_cast<std::size_t>(signals.phase[s])].state.c_str();
  }
}

void update_signals(const SimModel& m, const StepContext& ctx, const LaneState& lanes, const VehicleTable& veh,
                    const DetectorLog& log, SignalState& signals) {
  const double t = ctx.t();
  for (std::size_t s = 0; s < m.net.signals.size(); ++s) {
    const SignalProgram& p = m.net.signals[s];
    if (!p.actuated && signals.switched[s]) {
      // switched by a command: its phases in order, each for its duration
      while (ctx.step >= signals.next_check[s]) {
        const std::size_t k = (static_cast<std::size_t>(signals.phase[s]) + 1) % p.phases.size();
        signals.phase[s] = static_cast<std::int32_t>(k);
        signals.since[s] = signals.next_check[s];
        signals.next_check[s] = signals.since[s] + steps(p.phases[k].duration, ctx.dt);
      }
      signals.state[s] = p.phases[static_cast<std::size_t>(signals.phase[s])].state.c_str();
      continue;
    }
    if (!p.actuated) {
      const std::size_t k = p.phase_index_at(fixed_time_shown(m.cfg, t));
      signals.phase[s] = static_cast<std::int32_t>(k);
      signals.state[s] = p.phases[k].state.c_str();
      continue;
    }
    while (ctx.step >= signals.next_check[s]) {
      const std::size_t k = static_cast<std::size_t>(signals.phase[s]);
      const SignalPhase& ph = p.phases[k];
      const double elapsed = static_cast<double>(ctx.step - signals.since[s]) * ctx.dt;
      double gap = std::numeric_limits<double>::infinity();
      if (ph.green() && ph.actuated() && elapsed < ph.max() - 1e-9)
        for (DetectorId d : m.phase_detectors[s][k]) {
          const double g = since_detection(m, ctx, lanes, veh, log, d);
          if (g < p.actuated->max_gap) gap = std::min(gap, g);
        }
      if (gap < std::numeric_limits<double>::infinity()) {
        // extend: let the last detected vehicle reach the stop line
        double more = std::max({ph.min() - elapsed, p.actuated->detector_gap - gap, ctx.dt});
        more = std::ceil(elapsed + more - 1e-9) - elapsed;
        more = std::min(more, ph.max() - elapsed);
        signals.next_check[s] = ctx.step + steps(more, ctx.dt);
        break;
      }
      signals.phase[s] = static_cast<std::int32_t>((k + 1) % p.phases.size());
      signals.since[s] = ctx.step;
      signals.next_check[s] = ctx.step + steps(p.phases[static_cast<std::size_t>(signals.phase[s])].min(), ctx.dt);
    }
    signals.state[s] = p.phases[static_cast<std::size_t>(signals.phase[s])].state.c_str();
  }
}

void switch_signal(const SimModel& m, const StepContext& ctx, SignalState& signals, SignalId s, int phase,
                   double duration) {
  if (!s.valid() || s.index() >= m.net.signals.size()) throw InputError(fmt::format("no signal {}", s.value));
  const SignalProgram& p = m.net.signals[s.index()];
  if (phase < 0 || static_cast<std::size_t>(phase) >= p.phases.size())
    throw InputError(fmt::format("signal '{}': phase {} does not exist; its program has phases 0 to {}", p.id, phase,
                                 p.phases.size() - 1));
  if (!(std::isfinite(duration) && duration > 0.0 && duration <= 86400.0))
    throw InputError(fmt::format("signal '{}': phase duration {} s must be in (0, 86400]", p.id, duration));
  const std::size_t i = s.index();
  signals.switched[i] = 1;
  signals.phase[i] = phase;
  signals.since[i] = ctx.step;
  signals.next_check[i] = ctx.step + steps(duration, ctx.dt);
  signals.state[i] = p.phases[static_cast<std::size_t>(phase)].state.c_str();
}

}  // namespace psim
