// The Model dock: what was loaded and what was understood of the open robot (the app layer's
// modelSummary, as `tipover model` prints it): files, mass and COM, links, drive, frames, the
// arm's chains, the wheels and contacts, what was detected without a profile and the warnings.
#pragma once

#include <QWidget>

class QVBoxLayout;

namespace tipover::studio {

class StudioDocument;

class ModelPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ModelPanel(StudioDocument* document, QWidget* parent = nullptr);

 private:
  void rebuild();

  StudioDocument* document_;
  QWidget* content_ = nullptr;
  QVBoxLayout* layout_;
};

}  // namespace tipover::studio
