#include "ui/inspector/dancer_row.h"

#include <QColorDialog>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPixmap>
#include <QToolButton>

#include "ui/commands/set_dancer_command.h"
#include "ui/viewer/scene_builder.h"

namespace chaoreo {

DancerRow::DancerRow(Document* document, QWidget* parent) : QWidget(parent), document_(document) {
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(0, 0, 0, 0);
  name_ = new QLineEdit(this);
  name_->setObjectName("DancerNameField");
  name_->setMaxLength(static_cast<int>(kMaxDancerNameLength));
  name_->setClearButtonEnabled(true);
  name_->setToolTip(tr("Who dances this take: the view's caption names her"));
  color_ = new QToolButton(this);
  color_->setObjectName("DancerColorButton");
  color_->setToolTip(tr("The colour her body is drawn in"));
  defaultColor_ = new QToolButton(this);
  defaultColor_->setObjectName("DancerDefaultColorButton");
  defaultColor_->setText(QStringLiteral("↺"));
  defaultColor_->setToolTip(tr("Draw her in the colour of her place on screen"));
  row->addWidget(name_, 1);
  row->addWidget(color_);
  row->addWidget(defaultColor_);

  connect(name_, &QLineEdit::editingFinished, this, &DancerRow::editName);
  connect(color_, &QToolButton::clicked, this, &DancerRow::pickColor);
  connect(defaultColor_, &QToolButton::clicked, this, [this] { chooseColor(QColor()); });
  connect(document_, &Document::activeClipChanged, this, &DancerRow::refresh);
  connect(document_, &Document::dancerChanged, this, [this](int index) {
    if (index == document_->activeClipIndex()) refresh();
  });
  connect(document_, &Document::cleared, this, &DancerRow::refresh);
  refresh();
}

void DancerRow::refresh() {
  const int active = document_->activeClipIndex();
  const bool editable = active >= 0 && !document_->isDerived(active);
  setEnabled(editable);
  setToolTip(active >= 0 && !editable
                 ? tr("A variation is drawn in the colour of its place; name the dancer on her "
                      "own take")
                 : QString());
  name_->setText(editable ? QString::fromStdString(document_->dancer(active).name) : QString());
  name_->setPlaceholderText(active >= 0 && document_->clip(active).clip
                                ? QString::fromStdString(document_->clip(active).clip->name)
                                : QString());
  QPixmap swatch(14, 14);
  swatch.fill(dancerColor(*document_, active, 0));
  color_->setIcon(QIcon(swatch));
  defaultColor_->setEnabled(editable && !document_->dancer(active).color.empty());
}

void DancerRow::editName() {
  const int active = document_->activeClipIndex();
  if (active < 0) return;
  ProjectDancer dancer = document_->dancer(active);
  dancer.name = name_->text().trimmed().toStdString();
  pushDancerEdit(document_, active, std::move(dancer));
}

void DancerRow::pickColor() {
  const int active = document_->activeClipIndex();
  if (active < 0) return;
  const QColor picked =
      QColorDialog::getColor(dancerColor(*document_, active, 0), this, tr("Dancer's colour"));
  if (picked.isValid()) chooseColor(picked);
}

void DancerRow::chooseColor(const QColor& color) {
  const int active = document_->activeClipIndex();
  if (active < 0) return;
  ProjectDancer dancer = document_->dancer(active);
  dancer.color = color.isValid() ? color.name(QColor::HexRgb).toStdString() : std::string();
  pushDancerEdit(document_, active, std::move(dancer));
}

}  // namespace chaoreo
