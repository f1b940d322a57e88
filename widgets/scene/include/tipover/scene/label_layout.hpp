// Labels on a picture that never overlap: each label, most important first, goes where it was
// asked for or to the nearest free spot of a few tried around it (above, below, beside, by its
// own size); one with no free spot inside the view is left out. Keep-out boxes (a legend, a
// banner) are never covered. Pixels, y down. No Qt.
#pragma once

#include <optional>
#include <vector>

namespace tipover::studio {

struct ScreenBox {
  float x = 0.0f;  // left
  float y = 0.0f;  // top
  float width = 0.0f;
  float height = 0.0f;
  [[nodiscard]] bool overlaps(const ScreenBox& other) const;
  [[nodiscard]] bool insideView(float viewWidth, float viewHeight) const;
};

// wanted[i] placed in the order `priority` gives (indices into wanted; those not named are
// left out): the box where label i is drawn, or nothing when it is left out.
[[nodiscard]] std::vector<std::optional<ScreenBox>> placeLabels(
    const std::vector<ScreenBox>& wanted, const std::vector<int>& priority,
    const std::vector<ScreenBox>& keepOut, float viewWidth, float viewHeight);

}  // namespace tipover::studio
