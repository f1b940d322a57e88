// The 3D view's label placement against boxes drawn by hand: a free label stays where it
// was asked for, a label on another moves to the nearest free spot, none covers another or
// a keep-out box, and the least important is left out when no spot is free.
#include <gtest/gtest.h>

#include "tipover/scene/label_layout.hpp"

using namespace tipover::studio;

namespace {
void expectNoOverlaps(const std::vector<std::optional<ScreenBox>>& placed,
                      const std::vector<ScreenBox>& keepOut) {
  for (std::size_t i = 0; i < placed.size(); ++i) {
    if (!placed[i]) continue;
    for (const ScreenBox& k : keepOut) EXPECT_FALSE(placed[i]->overlaps(k)) << i;
    for (std::size_t j = i + 1; j < placed.size(); ++j)
      if (placed[j]) {
        EXPECT_FALSE(placed[i]->overlaps(*placed[j])) << i << ", " << j;
      }
  }
}
}  // namespace

TEST(LabelLayout, AFreeLabelStaysAndAnOverlappingOneMovesAside) {
  const std::vector<ScreenBox> wanted{{100, 100, 80, 20}, {130, 100, 80, 20}, {300, 50, 60, 20}};
  const auto placed = placeLabels(wanted, {0, 1, 2}, {}, 640, 480);
  ASSERT_TRUE(placed[0] && placed[1] && placed[2]);
  EXPECT_EQ(placed[0]->x, 100.0f);
  EXPECT_EQ(placed[0]->y, 100.0f);
  EXPECT_EQ(placed[2]->x, 300.0f);
  // Beside it still overlaps: 1.1 label heights up (22 px) is the nearest free spot.
  EXPECT_EQ(placed[1]->x, 130.0f);
  EXPECT_FLOAT_EQ(placed[1]->y, 100.0f - 22.0f);
  expectNoOverlaps(placed, {});
}

TEST(LabelLayout, KeepOutBoxesAndEdgesWinAndTheLeastImportantGoes) {
  // Four labels on one spot in a view just large enough for three stacked ones; a legend
  // takes the bottom strip.
  const std::vector<ScreenBox> keepOut{{0, 70, 100, 30}};
  const std::vector<ScreenBox> wanted(4, ScreenBox{20, 25, 60, 20});
  const auto placed = placeLabels(wanted, {3, 2, 1, 0}, keepOut, 100, 100);
  EXPECT_TRUE(placed[3] && placed[2]);
  EXPECT_EQ(placed[3]->y, 25.0f);  // the first placed keeps its spot
  EXPECT_FALSE(placed[0]);         // the last placed has no room left
  for (const auto& box : placed)
    if (box) {
      EXPECT_TRUE(box->insideView(100, 100));
    }
  expectNoOverlaps(placed, keepOut);
}
