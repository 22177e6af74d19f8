// Phase 0, renumbering (docs/engine.md, "Vehicles in lane order"): the vehicles' slots are
// numbered anew: first those that have left for good (arrived or removed), in the order of their
// slots, so that those of earlier renumberings keep theirs and only the rest is moved; then the
// vehicles on the lanes, lane by lane and front first; last the teleporting ones. The phases
// visit the vehicles in lane order, so that they then read and write each column in sequence,
// and the parts of the lanes on threads (sim/lane_parts.hpp) hold ranges of slots. Every stored
// slot is mapped to the new one; what a vehicle draws and where it stands in outputs follow its
// key, which does not change (so the results are those of the run without renumbering, to the
// bit).
#include <cstdint>
#include <iterator>
#include <vector>

#include "sim/phases.hpp"

namespace psim {

namespace {

// col[k] = old col[perm[k]] for k >= first (perm is the identity below `first`), for a column
// of `ring` entries per vehicle (1, or the leader information's ring).
template <class T>
void permute(std::vector<T>& col, const std::vector<std::int32_t>& perm, std::size_t first, std::size_t ring = 1) {
  std::vector<T> old(std::make_move_iterator(col.begin() + static_cast<std::ptrdiff_t>(first * ring)),
                     std::make_move_iterator(col.end()));
  for (std::size_t k = first; k < perm.size(); ++k)
    for (std::size_t r = 0; r < ring; ++r)
      col[k * ring + r] = std::move(old[(static_cast<std::size_t>(perm[k]) - first) * ring + r]);
}

}  // namespace

void renumber_vehicles(SimData& d, Workers& workers) {
  VehicleTable& veh = d.veh;
  const std::size_t n = veh.size();
  // the new order: slot k is the vehicle perm[k]; renamed[old] is its new slot
  std::vector<std::int32_t> perm;
  perm.reserve(n);
  std::vector<std::int32_t> renamed(n, -1);
  auto take = [&](std::size_t k) {
    renamed[k] = static_cast<std::int32_t>(perm.size());
    perm.push_back(static_cast<std::int32_t>(k));
  };
  for (std::size_t k = 0; k < n; ++k)
    if (!veh.active[k] && veh.gone(k)) take(k);
  for (const auto& order : d.lanes.order)
    for (const VehicleId i : order) take(i.index());
  for (std::size_t k = 0; k < n; ++k)
    if (renamed[k] < 0) take(k);
  d.scratch.gone_below = 0;  // (the slots are numbered anew)
  std::size_t first = 0;  // slots below it stay
  while (first < n && perm[first] == static_cast<std::int32_t>(first)) ++first;
  if (first == n) return;
  // the columns, shared out among the threads
  const int parts = workers.size();
  workers.run([&](int p) {
    int c = 0;
    veh.for_each_column([&](auto& col) {
      if (c++ % parts == p) permute(col, perm, first);
    });
    if (c % parts == p) {
      permute(veh.info_a, perm, first, veh.info_ring);
      permute(veh.info_intent, perm, first, veh.info_ring);
    }
  });
  // every slot kept anywhere
  auto rename = [&](VehicleId& i) {
    if (i.valid()) i = VehicleId(renamed[i.index()]);
  };
  for (std::size_t k = first; k < n; ++k)
    veh.slot_of_key[static_cast<std::size_t>(veh.key[k])] = VehicleId(static_cast<std::int32_t>(k));
  for (VehicleId& i : veh.leader) rename(i);
  for (VehicleId& i : veh.plat_target) rename(i);
  for (auto& order : d.lanes.order)
    for (VehicleId& i : order) rename(i);
  for (Approach& a : d.lanes.approach) rename(a.vehicle);
  for (SlowDown& s : d.lanes.slow_downs) rename(s.vehicle), rename(s.changer);
  for (Crossing& c : d.detectors.crossings) rename(c.vehicle);
  for (Platoon& p : d.platoons.platoons)
    for (VehicleId& i : p.members) rename(i);
  for (PlatoonEvent& e : d.platoons.events) rename(e.vehicle);
  for (PlatoonCrossing& c : d.platoons.crossings) rename(c.vehicle);
  for (auto* list : {&d.stopping, &d.commanded, &d.teleports.due, &d.arrivals, &d.removed})
    for (VehicleId& i : *list) rename(i);
  for (Teleport& t : d.teleports.under_way) rename(t.vehicle);
  for (CollisionEvent& c : d.counters.collision_events) rename(c.vehicle), rename(c.leader);
  for (TeleportEvent& t : d.counters.teleport_events) rename(t.vehicle), rename(t.leader);
}

}  // namespace psim
