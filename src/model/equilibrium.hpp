// Equilibrium headway and flow (paper eqs. 6 and 14-16; docs/models.md), computed
// from the same kernels the simulation uses.
#pragma once
#include "model/cf/model.hpp"
#include "model/vehicle_class.hpp"

namespace psim {

// Smallest gap at which a vehicle at speed v behind a leader at the same speed has
// a >= 0: the equilibrium gap of the kernel (bisection on the kernel itself).
double equilibrium_gap(const CarFollowingModel& m, double v);

// Equilibrium headway at v = v_l = v_max, s: (g_e + l) / v_max; eq. 6 gives tau + (g_min + l)/v_max.
double equilibrium_headway(const CarFollowingModel& m, double length);

// Eq. 14: mean headway with a share lambda of equipped vehicles (tau_e, g_min_e).
struct MixParams {
  double tau, g_min;      // s, m: ordinary vehicles
  double tau_e, g_min_e;  // s, m: equipped vehicles
  double length, v_max;   // m, m/s
};
double mixed_headway(const MixParams& p, double lambda);
// Eq. 15: free road, veh/min.
double mixed_flow_free(const MixParams& p, double lambda);
// Eq. 16: red light downstream at link length delta (m) with k lanes, veh/min.
double mixed_flow_red(const MixParams& p, double lambda, double delta, int k);

// Eq. 14 parameters for ordinary/equipped classes of a table (the equipped class's own
// tau, g_min: e.g. 0.8 s and 3 m for CACC).
MixParams mix_params(const ClassTable& classes, ClassId ordinary, ClassId equipped);

}  // namespace psim
