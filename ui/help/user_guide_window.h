#pragma once
// Help > User Guide: docs/user-guide.md and the pages it links to, read inside the editor with
// their pictures (installed as share/chaoreo/docs; the source tree's docs/ from a build tree).
// One window beside the editor, so the dancer can follow the steps while doing them.

#include <QDialog>
#include <QHash>
#include <QSize>
#include <QString>

class QTextBrowser;

namespace chaoreo {

// The folder holding user-guide.md, or an empty string when the guide is not installed.
QString userGuideFolder();

class UserGuideWindow : public QDialog {
  Q_OBJECT

 public:
  explicit UserGuideWindow(const QString& folder, QWidget* parent = nullptr);
  QTextBrowser* browser() const { return browser_; }

  // Raises the guide already open beside `parent`, or opens it; says so when it is missing.
  static void showFor(QWidget* parent);

 protected:
  // The page's width is the browser viewport's, known once the layout has placed it.
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  // The pictures are screenshots 1200-1600 px wide: each is shown at most as wide as the page,
  // not cut off at its right edge.
  void fitPictures();

  QTextBrowser* browser_ = nullptr;
  QHash<QString, QSize> pictureSizes_;  // read once per picture, not on every resize
};

}  // namespace chaoreo
