#pragma once
// One joint's transition graph (the seed's figure 3): the joint's most visited states as
// nodes (at most `maxNodes`, so the picture stays readable), the corpus transitions between
// them as edges, thicker and brighter the more probable, laid out by forceLayout. The state
// the shown clip's joint is in at the current frame is lit.

#include <QWidget>
#include <memory>
#include <vector>

#include "ui/graph/force_layout.h"

namespace chaoreo {

class GrammarModel;

class TransitionGraphView : public QWidget {
  Q_OBJECT

 public:
  explicit TransitionGraphView(QWidget* parent = nullptr);

  // Shows `joint` of `model` (null: nothing). Recomputes the layout.
  void setGraph(std::shared_ptr<const GrammarModel> model, int joint, int maxNodes = 40);
  // The vocabulary state to light, -1 for none.
  void setCurrentState(int state);

  int joint() const { return joint_; }
  int currentState() const { return current_; }
  // Vocabulary states drawn, in node order, and the edges drawn between them.
  const std::vector<int>& shownStates() const { return states_; }
  int shownEdgeCount() const { return static_cast<int>(edges_.size()); }
  QSize sizeHint() const override { return {420, 360}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  struct Edge {
    int from = 0;  // node indices
    int to = 0;
    double probability = 0;
  };
  QPointF nodePosition(int node) const;

  std::shared_ptr<const GrammarModel> model_;
  int joint_ = -1;
  int current_ = -1;
  std::vector<int> states_;
  std::vector<long long> visits_;
  std::vector<Edge> edges_;
  std::vector<QPointF> layout_;
};

}  // namespace chaoreo
