#include "experiment/hrpsys_pattern.h"

#include <cmath>
#include <stdexcept>

#include "experiment/number_format.h"

namespace odori {

std::string HrpsysPosText(const WholeBodySamples& samples) {
  // shape: one row per time, one column per joint
  const Eigen::Index rows = static_cast<Eigen::Index>(samples.time_s.size());
  const Eigen::Index cols = static_cast<Eigen::Index>(samples.joint_names.size());
  if (cols == 0) throw std::invalid_argument("HrpsysPosText: no joints");
  if (samples.angles.rows() != rows || samples.angles.cols() != cols)
    throw std::invalid_argument("HrpsysPosText: angles are " + std::to_string(samples.angles.rows()) + " x " +
                                std::to_string(samples.angles.cols()) + ", expected " + std::to_string(rows) + " x " +
                                std::to_string(cols) + " (times x joints)");

  // every number finite, times strictly increasing (interpolator::load takes
  // t_{k+1} - t_k as the duration of step k)
  for (Eigen::Index r = 0; r < rows; ++r) {
    const double t = samples.time_s[static_cast<size_t>(r)];
    if (!std::isfinite(t)) throw std::invalid_argument("HrpsysPosText: time of sample " + std::to_string(r) + " is not finite");
    if (r > 0 && !(t > samples.time_s[static_cast<size_t>(r - 1)]))
      throw std::invalid_argument("HrpsysPosText: time of sample " + std::to_string(r) + " = " + FormatNumber(t) +
                                  " s does not increase");
    for (Eigen::Index c = 0; c < cols; ++c)
      if (!std::isfinite(samples.angles(r, c)))
        throw std::invalid_argument("HrpsysPosText: " + samples.joint_names[static_cast<size_t>(c)] + " at sample " +
                                    std::to_string(r) + " is not finite");
  }

  // "t q_0 ... q_{n-1}" per line, space separated (hrpsys-base reads with >>)
  std::string text;
  text.reserve(static_cast<size_t>(rows * (cols + 1) * 24));
  for (Eigen::Index r = 0; r < rows; ++r) {
    text += FormatNumber(samples.time_s[static_cast<size_t>(r)]);
    for (Eigen::Index c = 0; c < cols; ++c) {
      text += ' ';
      text += FormatNumber(samples.angles(r, c));
    }
    text += '\n';
  }
  return text;
}

}  // namespace odori
