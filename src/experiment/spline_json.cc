#include "experiment/spline_json.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace odori {

using Json = nlohmann::ordered_json;

std::string SplineJson(const CubicSpline& spline) {
  // key order as in DESIGN.md §3
  Json j;
  j["format"] = kSplineFormat;
  j["t0_s"] = spline.t0_s();
  j["knot_period_s"] = spline.knot_period_s();
  j["joints"] = spline.joint_names();
  Json points = Json::object();
  for (int c = 0; c < spline.num_joints(); ++c) {
    Json column = Json::array();
    for (int i = 0; i < spline.num_control_points(); ++i) column.push_back(spline.control_points()(i, c));
    points[spline.joint_names()[c]] = std::move(column);
  }
  j["control_points"] = std::move(points);
  return j.dump(1) + "\n";
}

void WriteSplineJson(const CubicSpline& spline, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  out << SplineJson(spline);
  if (!out) throw std::runtime_error(path + ": write failed");
}

CubicSpline ParseSplineJson(const std::string& text, const std::string& origin) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw SplineFormatError(origin + ": not JSON: " + e.what());
  }
  auto fail = [&](const std::string& what) -> SplineFormatError { return SplineFormatError(origin + ": " + what); };
  if (!j.is_object()) throw fail("must be a JSON object");
  if (!j.contains("format") || j["format"] != kSplineFormat)
    throw fail("format = " + (j.contains("format") ? j["format"].dump() : std::string("(missing)")) + " must be \"" +
               kSplineFormat + "\"");
  for (const char* key : {"t0_s", "knot_period_s"})
    if (!j.contains(key) || !j[key].is_number()) throw fail(std::string(key) + " must be a number");
  const double t0 = j["t0_s"].get<double>();
  const double period = j["knot_period_s"].get<double>();
  if (!std::isfinite(t0)) throw fail("t0_s must be finite");
  if (!(period > 0.0) || !std::isfinite(period)) throw fail("knot_period_s = " + j["knot_period_s"].dump() + " must be > 0");
  if (!j.contains("joints") || !j["joints"].is_array() || j["joints"].empty())
    throw fail("joints must be a non-empty list of names");
  if (!j.contains("control_points") || !j["control_points"].is_object()) throw fail("control_points must be an object");

  // one column per joint, all of the same length >= 4
  std::vector<std::string> names;
  for (const auto& n : j["joints"]) {
    if (!n.is_string()) throw fail("joints must be a list of names");
    names.push_back(n.get<std::string>());
  }
  const Json& points = j["control_points"];
  if (points.size() != names.size())
    throw fail("control_points has " + std::to_string(points.size()) + " joints, joints lists " +
               std::to_string(names.size()));
  Eigen::MatrixXd matrix;
  for (size_t c = 0; c < names.size(); ++c) {
    if (!points.contains(names[c]) || !points[names[c]].is_array())
      throw fail("control_points." + names[c] + " is missing (every joint needs its control points)");
    const Json& column = points[names[c]];
    if (column.size() < 4) throw fail("control_points." + names[c] + " has " + std::to_string(column.size()) + " points, needs >= 4");
    if (c == 0) matrix.resize(static_cast<Eigen::Index>(column.size()), static_cast<Eigen::Index>(names.size()));
    if (static_cast<Eigen::Index>(column.size()) != matrix.rows())
      throw fail("control_points." + names[c] + " has " + std::to_string(column.size()) + " points, " + names[0] + " has " +
                 std::to_string(matrix.rows()));
    for (size_t i = 0; i < column.size(); ++i) {
      if (!column[i].is_number() || !std::isfinite(column[i].get<double>()))
        throw fail("control_points." + names[c] + "[" + std::to_string(i) + "] must be a finite number");
      matrix(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c)) = column[i].get<double>();
    }
  }
  return CubicSpline(t0, period, names, matrix);
}

CubicSpline ReadSplineJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SplineFormatError(path + ": cannot read (no such file)");
  std::stringstream text;
  text << in.rdbuf();
  return ParseSplineJson(text.str(), path);
}

}  // namespace odori
