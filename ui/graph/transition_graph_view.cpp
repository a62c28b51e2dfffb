#include "ui/graph/transition_graph_view.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/grammar/grammar_model.h"

namespace chaoreo {
namespace {
constexpr double kMargin = 26.0;
}  // namespace

TransitionGraphView::TransitionGraphView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(240, 200);
}

void TransitionGraphView::setGraph(std::shared_ptr<const GrammarModel> model, int joint,
                                   int maxNodes) {
  model_ = std::move(model);
  joint_ = joint;
  states_.clear();
  visits_.clear();
  edges_.clear();
  layout_.clear();
  if (model_ && joint >= 0 && joint < model_->jointCount() && model_->isModelled(joint)) {
    const TransitionGraph& graph = model_->graph(joint);
    // The most visited states: C(q) counts the corpus transitions out of each state.
    std::vector<int> all(static_cast<std::size_t>(graph.stateCount()));
    std::iota(all.begin(), all.end(), 0);
    std::stable_sort(all.begin(), all.end(),
                     [&](int a, int b) { return graph.outCount(a) > graph.outCount(b); });
    all.resize(std::min<std::size_t>(all.size(), static_cast<std::size_t>(maxNodes)));
    std::sort(all.begin(), all.end());
    states_ = all;
    std::vector<int> node(static_cast<std::size_t>(graph.stateCount()), -1);
    for (std::size_t i = 0; i < states_.size(); ++i) {
      node[static_cast<std::size_t>(states_[i])] = static_cast<int>(i);
      visits_.push_back(graph.outCount(states_[i]));
    }
    std::vector<LayoutEdge> layoutEdges;
    for (const Transition& t : graph.edges()) {
      const int a = node[static_cast<std::size_t>(t.from)];
      const int b = node[static_cast<std::size_t>(t.to)];
      if (a < 0 || b < 0 || a == b) continue;  // self-loops are the dwelling, not drawn
      const double p = std::exp(-t.weight);
      edges_.push_back({a, b, p});
      layoutEdges.push_back({a, b, 0.5 + 2 * p});
    }
    layout_ = forceLayout(static_cast<int>(states_.size()), layoutEdges);
  }
  update();
}

void TransitionGraphView::setCurrentState(int state) {
  if (state == current_) return;
  current_ = state;
  update();
}

QPointF TransitionGraphView::nodePosition(int node) const {
  const QPointF& p = layout_[static_cast<std::size_t>(node)];
  return {kMargin + p.x() * (width() - 2 * kMargin),
          kMargin + 30 + p.y() * (height() - 2 * kMargin - 30)};
}

void TransitionGraphView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), QColor(24, 26, 32));
  if (states_.empty()) {
    p.setPen(QColor(160, 160, 170));
    p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap,
               model_ ? tr("This joint is not modelled.")
                      : tr("The transition graph appears here once a grammar is trained."));
    return;
  }
  // Edges: an arrow from each state to the next, brighter and thicker the more probable.
  for (const Edge& e : edges_) {
    const QPointF a = nodePosition(e.from), b = nodePosition(e.to);
    const QPointF d = b - a;
    const double length = std::hypot(d.x(), d.y());
    if (length < 1) continue;
    const QPointF u = d / length;
    const QPointF tip = b - u * 7.0;
    const int alpha = static_cast<int>(60 + 195 * std::sqrt(e.probability));
    QPen pen(QColor(140, 180, 255, alpha), 0.6 + 3.0 * e.probability);
    p.setPen(pen);
    p.drawLine(a + u * 7.0, tip);
    const QPointF n(-u.y(), u.x());
    QPolygonF head;
    head << tip << tip - u * 6 + n * 3 << tip - u * 6 - n * 3;
    p.setBrush(pen.color());
    p.drawPolygon(head);
  }
  // Nodes: area by how often the state is visited; the current state lit.
  const long long most = std::max<long long>(1, *std::max_element(visits_.begin(), visits_.end()));
  for (std::size_t i = 0; i < states_.size(); ++i) {
    const QPointF c = nodePosition(static_cast<int>(i));
    const double r = 4.0 + 6.0 * std::sqrt(static_cast<double>(visits_[i]) / most);
    const bool lit = states_[i] == current_;
    p.setPen(QPen(lit ? QColor(255, 240, 180) : QColor(200, 205, 215), lit ? 2.5 : 1.0));
    p.setBrush(lit ? QColor(255, 200, 60) : QColor(70, 90, 130));
    p.drawEllipse(c, lit ? r + 3 : r, lit ? r + 3 : r);
    p.setPen(QColor(220, 220, 225));
    const std::string& label = model_->vocabulary(joint_).label(states_[i]);
    p.drawText(c + QPointF(r + 2, -r),
               label.empty() ? QString::number(states_[i]) : QString::fromStdString(label));
  }
  p.setPen(QColor(220, 220, 225));
  const QString name =
      QString::fromStdString(model_->skeleton().joints[static_cast<std::size_t>(joint_)].name);
  const bool shown = std::find(states_.begin(), states_.end(), current_) != states_.end();
  p.drawText(QRectF(8, 4, width() - 16, 36), Qt::AlignLeft | Qt::TextWordWrap,
             tr("%1: %2 of %3 states (most visited), %4 transitions; now in state %5%6")
                 .arg(name)
                 .arg(states_.size())
                 .arg(model_->stateCount(joint_))
                 .arg(edges_.size())
                 .arg(current_)
                 .arg(current_ >= 0 && !shown ? tr(" (not drawn)") : QString()));
}

}  // namespace chaoreo
