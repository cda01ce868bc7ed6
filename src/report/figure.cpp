#include "report/figure.hpp"

#include <cmath>
#include <cstdio>

namespace heptaplan {

Rgb joint_color(int joint) {
  constexpr int n = sizeof kOkabeIto / sizeof kOkabeIto[0];
  return kOkabeIto[((joint % n) + n) % n];
}

Ticks nice_ticks(double lo, double hi, int target) {
  Ticks t;
  const double raw = (hi - lo) / std::max(target, 1);
  if (!(raw > 0.0) || !std::isfinite(raw)) return t;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double n = raw / magnitude;
  t.step = (n < 1.5 ? 1.0 : n < 3.5 ? 2.0 : n < 7.5 ? 5.0 : 10.0) * magnitude;
  const double slack = 1e-9 * t.step;
  // Integer multiples, so 0.1 * 3 reads 0.3 and not 0.30000000000000004 after rounding.
  for (double k = std::ceil((lo - slack) / t.step); k * t.step <= hi + slack; ++k) t.values.push_back(k * t.step);
  return t;
}

std::pair<double, double> nice_range(double lo, double hi, int target) {
  const double step = nice_ticks(lo, hi, target).step;
  return {std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step};
}

std::string tick_label(double value, double step) {
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  if (std::abs(value) < 0.5 * step) value = 0.0;  // never "-0"
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, std::abs(value));
  return (value < 0 ? "\u2212" : "") + std::string(buffer);
}

double text_width(const std::string& text, double size) {
  double units = 0.0;
  for (unsigned char c : text) {
    if ((c & 0xC0) == 0x80) continue;  // UTF-8 continuation byte
    units += c == ' ' || c == '.' || c == ',' || c == 'i' || c == 'l' || c == '1' ? 0.32
             : (c >= 'A' && c <= 'Z') || c == 'm' || c == 'w'                     ? 0.72
                                                                                  : 0.6;
  }
  return units * size;
}

}  // namespace heptaplan
