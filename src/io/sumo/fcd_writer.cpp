#include "io/sumo/fcd_writer.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "io/xml_file.hpp"

namespace psim {


MapPose pose_on(const Lane& lane, double pos) {
  const auto& s = lane.shape;
  if (s.size() < 2) return {};
  double total = 0.0;
  for (std::size_t k = 1; k < s.size(); ++k) total += std::hypot(s[k].x - s[k - 1].x, s[k].y - s[k - 1].y);
  // SUMO scales lane positions to the drawn shape when the two lengths differ
  double d = std::clamp(pos, 0.0, lane.length) * (lane.length > 0.0 ? total / lane.length : 0.0);
  for (std::size_t k = 1; k < s.size(); ++k) {
    const double dx = s[k].x - s[k - 1].x, dy = s[k].y - s[k - 1].y;
    const double seg = std::hypot(dx, dy);
    if (d <= seg || k + 1 == s.size()) {
      const double f = seg > 0.0 ? std::min(d / seg, 1.0) : 0.0;
      double angle = std::atan2(dx, dy) * 180.0 / std::numbers::pi;
      if (angle < 0.0) angle += 360.0;
      return {s[k - 1].x + f * dx, s[k - 1].y + f * dy, angle};
    }
    d -= seg;
  }
  return {};
}

FcdWriter::FcdWriter(std::ostream& os, NameOf name, double every)
    : os_(os), name_(std::move(name)), every_(every) {
  os_ << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fcd-export>\n";
}

void FcdWriter::record(const Engine& w) {
  const double t = w.time();
  const double k = std::round(t / every_);
  if (std::abs(t - k * every_) > 1e-9) return;
  const VehicleTable& vt = w.vehicles();
  const Network& net = w.network();
  os_ << fmt::format("    <timestep time=\"{:.2f}\">\n", t);
  for (std::size_t n = 0; n < vt.size(); ++n) {
    if (!vt.active[n]) continue;
    const Lane& lane = net.lane(vt.lane[n]);
    const MapPose p = pose_on(lane, vt.x[n]);
    const std::string id = vt.trip[n] >= 0 ? name_(vt.trip[n], n) : std::to_string(n);
    os_ << fmt::format(
        "        <vehicle id=\"{}\" x=\"{:.2f}\" y=\"{:.2f}\" angle=\"{:.2f}\" type=\"{}\" speed=\"{:.2f}\" "
        "pos=\"{:.2f}\" lane=\"{}\" slope=\"0.00\"/>\n",
        xml_escape(id), p.x, p.y, p.angle, xml_escape(w.classes()[vt.cls[n]].name), vt.v[n], vt.x[n],
        xml_escape(lane.id));
  }
  os_ << "    </timestep>\n";
}

void FcdWriter::finish() {
  if (finished_) return;
  finished_ = true;
  os_ << "</fcd-export>\n";
}

}  // namespace psim
