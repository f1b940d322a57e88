#include "tipover/scene/label_layout.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace tipover::studio {

bool ScreenBox::overlaps(const ScreenBox& o) const {
  return x < o.x + o.width && o.x < x + width && y < o.y + o.height && o.y < y + height;
}

bool ScreenBox::insideView(float viewWidth, float viewHeight) const {
  return x >= 0.0f && y >= 0.0f && x + width <= viewWidth && y + height <= viewHeight;
}

std::vector<std::optional<ScreenBox>> placeLabels(const std::vector<ScreenBox>& wanted,
                                                  const std::vector<int>& priority,
                                                  const std::vector<ScreenBox>& keepOut,
                                                  float viewWidth, float viewHeight) {
  // The spots tried, in label sizes, nearest first.
  struct Shift {
    float dx, dy;
  };
  std::vector<Shift> shifts;
  for (const float dx : {0.0f, -0.6f, 0.6f})
    for (const float dy : {0.0f, -1.1f, 1.1f, -2.2f, 2.2f}) shifts.push_back({dx, dy});
  std::stable_sort(shifts.begin(), shifts.end(), [](const Shift& a, const Shift& b) {
    return std::hypot(a.dx, a.dy) < std::hypot(b.dx, b.dy);
  });

  std::vector<std::optional<ScreenBox>> placed(wanted.size());
  std::vector<ScreenBox> taken = keepOut;
  for (const int i : priority) {
    if (i < 0 || i >= static_cast<int>(wanted.size())) continue;
    const ScreenBox& box = wanted[static_cast<std::size_t>(i)];
    for (const Shift& shift : shifts) {
      ScreenBox at = box;
      at.x += shift.dx * box.width;
      at.y += shift.dy * box.height;
      const bool free = std::none_of(taken.begin(), taken.end(),
                                     [&at](const ScreenBox& other) { return at.overlaps(other); });
      if (free && at.insideView(viewWidth, viewHeight)) {
        placed[static_cast<std::size_t>(i)] = at;
        taken.push_back(at);
        break;
      }
    }
  }
  return placed;
}

}  // namespace tipover::studio
