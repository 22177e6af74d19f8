// Phase 0, renumbering (docs/engine.md, "Vehicles in lane order"): the vehicles' slots are
// numbered anew in lane order, lane by lane and front first, then those off the lanes (left,
// teleporting) in the order of their slots. The phases visit the vehicles in lane order, so that
// they then read and write each column in sequence, and the parts of the lanes on threads
// (sim/lane_parts.hpp) hold ranges of slots. Every stored slot is mapped to the new one; what a
// vehicle draws and where it stands in outputs follow its key, which does not change (so the
// results are those of the run without renumbering, to the bit).
#include <numeric>
#include <type_traits>

#include "sim/phases.hpp"

namespace psim {

namespace {

// col[k] = old[perm[k]], into storage with the same capacity (the column keeps growing by push_back).
template <class T>
void permute(std::vector<T>& col, const std::vector<std::int32_t>& perm) {
  std::vector<T> out;
  out.reserve(col.capacity());
  for (const std::int32_t from : perm) out.push_back(std::move(col[static_cast<std::size_t>(from)]));
  col.swap(out);
}

// The same for a column of `ring` entries per vehicle (the leader information).
template <class T>
void permute_rings(std::vector<T>& col, std::size_t ring, const std::vector<std::int32_t>& perm) {
  std::vector<T> out;
  out.reserve(col.capacity());
  for (const std::int32_t from : perm) {
    const auto at = col.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(from) * ring);
    out.insert(out.end(), at, at + static_cast<std::ptrdiff_t>(ring));
  }
  col.swap(out);
}

}  // namespace

void renumber_vehicles(SimData& d, Workers& workers) {
  VehicleTable& veh = d.veh;
  const std::size_t n = veh.size();
  // the new order: slot k is the vehicle perm[k]; renamed[old] is its new slot
  std::vector<std::int32_t> perm;
  perm.reserve(n);
  std::vector<std::int32_t> renamed(n, -1);
  for (const auto& order : d.lanes.order)
    for (const VehicleId i : order) {
      renamed[i.index()] = static_cast<std::int32_t>(perm.size());
      perm.push_back(i.value);
    }
  for (std::size_t k = 0; k < n; ++k)
    if (renamed[k] < 0) {
      renamed[k] = static_cast<std::int32_t>(perm.size());
      perm.push_back(static_cast<std::int32_t>(k));
    }
  // the columns, shared out among the threads
  const int parts = workers.size();
  workers.run([&](int p) {
    int c = 0;
    veh.for_each_column([&](auto& col) {
      if (c++ % parts == p) permute(col, perm);
    });
    if (c % parts == p) {
      permute_rings(veh.info_a, veh.info_ring, perm);
      permute_rings(veh.info_intent, veh.info_ring, perm);
    }
  });
  // every slot kept anywhere
  auto rename = [&](VehicleId& i) {
    if (i.valid()) i = VehicleId(renamed[i.index()]);
  };
  for (std::size_t k = 0; k < n; ++k)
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
