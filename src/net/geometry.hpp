// Lane shapes for networks described by node coordinates (scenario files), so that every run
// can place its vehicles on the map (FCD output, the viewer: docs/outputs.md). SUMO networks
// bring their own shapes (SUMO's lane shapes), which are kept.
#pragma once
#include <vector>

#include "net/network.hpp"

namespace psim {

inline constexpr double kLaneWidth = 3.2;  // m, SUMO's default lane width

// Every lane without a shape gets one: a lane of a link between two nodes runs parallel to the
// line from node to node, `node_radius` short of each junction centre, offset by its index to
// the right (driving on the right; a two-way road's lanes lie right of its centre line, a
// one-way road's are centred on it). A junction lane joins the end of the lane it comes from
// to the start of the lane it leads to, curved through the junction (a quadratic Bézier).
// `node_radius[n]` is node n's radius (m); missing entries count as 0.
void lay_out_lane_shapes(Network& net, const std::vector<double>& node_radius);

// x, y (m) and SUMO's angle (degrees clockwise from north) at lane-local position `pos` of a
// lane with a shape (0, 0, 0 without one). SUMO scales lane positions to the drawn shape when
// the two lengths differ: `shape_len` is the shape's own length (shape_length).
struct MapPose {
  double x = 0.0, y = 0.0, angle = 0.0;
};
double shape_length(const Lane& lane);
MapPose pose_on(const Lane& lane, double pos, double shape_len);
inline MapPose pose_on(const Lane& lane, double pos) { return pose_on(lane, pos, shape_length(lane)); }

// How far along lane `a` (m, lane-local) its centre line stays within `apart` m of lane b's:
// where two junction lanes leave one lane side by side, the part of the junction they share
// (SUMO's distance to divergence). 0 where either has no shape.
double shared_start(const Lane& a, const Lane& b, double apart);

}  // namespace psim
