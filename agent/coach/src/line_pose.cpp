#include "coulomb/coach/line_pose.h"

#include <array>
#include <cmath>

namespace coulomb {
namespace {

// Team-frame direction from a robot on the field to each line's nearest point
// (ReportedLine order: own goal, opponent goal, left, right).
constexpr std::array<double, kReportedLineCount> kNormalDeg{180.0, 0.0, 90.0, -90.0};

}  // namespace

std::optional<LinePose> pose_from_lines(const PlayerWorldData& report, const FieldSize& field) {
  const LineSighting& own = report.lines[static_cast<std::size_t>(ReportedLine::OwnGoal)];
  const LineSighting& opp = report.lines[static_cast<std::size_t>(ReportedLine::OppGoal)];
  const LineSighting& left = report.lines[static_cast<std::size_t>(ReportedLine::Left)];
  const LineSighting& right = report.lines[static_cast<std::size_t>(ReportedLine::Right)];
  if (!(own.seen || opp.seen) || !(left.seen || right.seen)) return std::nullopt;
  // Heading: the circular mean of what each seen line says.
  Vec2 heading(0.0, 0.0);
  for (std::size_t i = 0; i < report.lines.size(); ++i) {
    const LineSighting& line = report.lines[i];
    if (line.seen) heading += polar_to_vec(1.0, kNormalDeg[i] + (line.beyond ? 180.0 : 0.0) - line.nearest.angle);
  }
  if (heading.norm() < 1e-9) return std::nullopt;  // the lines contradict each other
  // Position: each line's distance fixes one coordinate; two parallel lines are averaged.
  double x = 0.0, y = 0.0;
  int xs = 0, ys = 0;
  auto inside = [](const LineSighting& line) { return line.beyond ? -line.nearest.distance : line.nearest.distance; };
  if (own.seen) x += -field.half_length + inside(own), ++xs;
  if (opp.seen) x += field.half_length - inside(opp), ++xs;
  if (left.seen) y += field.half_width - inside(left), ++ys;
  if (right.seen) y += -field.half_width + inside(right), ++ys;
  LinePose pose;
  pose.position = Vec2(x / xs, y / ys);
  pose.heading_deg = vec_angle_deg(heading);
  return pose;
}

Polar seen_from(const LinePose& pose, const Vec2& point) {
  const Vec2 d = point - pose.position;
  return {d.norm(), normalize_deg(vec_angle_deg(d) - pose.heading_deg)};
}

Vec2 placed_from(const LinePose& pose, const Polar& seen) {
  return pose.position + polar_to_vec(seen.distance, seen.angle + pose.heading_deg);
}

}  // namespace coulomb
