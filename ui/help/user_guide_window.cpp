#include "ui/help/user_guide_window.h"

#include <QBuffer>
#include <QDesktopServices>
#include <QDialogButtonBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QImageReader>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollBar>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextCursor>
#include <QTextDocument>
#include <QUrl>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "ui/app/installed_data.h"

namespace chaoreo {
namespace {

constexpr const char* kGuidePage = "user-guide.md";

}  // namespace

QString userGuideFolder() {
  return findInstalledData(QStringLiteral(CHAOREO_DOCS_DIR_FROM_BIN),
                           QStringLiteral(CHAOREO_SOURCE_DOCS_DIR), kGuidePage);
}

UserGuideWindow::UserGuideWindow(const QString& folder, QWidget* parent) : QDialog(parent) {
  setObjectName("UserGuideWindow");
  setWindowTitle(tr("Chaoreo User Guide"));
  auto* column = new QVBoxLayout(this);
  auto* row = new QHBoxLayout;
  auto* back = new QPushButton(tr("Back"), this);
  auto* forward = new QPushButton(tr("Forward"), this);
  auto* home = new QPushButton(tr("Guide"), this);
  home->setToolTip(tr("Back to the guide's first page"));
  row->addWidget(back);
  row->addWidget(forward);
  row->addWidget(home);
  row->addStretch(1);
  column->addLayout(row);

  browser_ = new QTextBrowser(this);
  // Pages link to each other as relative .md files: QTextBrowser reads those as Markdown and
  // finds their images beside them. Web links go to the user's browser.
  browser_->setOpenExternalLinks(true);
  browser_->setSource(QUrl::fromLocalFile(folder + "/" + kGuidePage));
  column->addWidget(browser_, 1);
  browser_->viewport()->installEventFilter(this);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  column->addWidget(buttons);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::close);
  connect(back, &QPushButton::clicked, browser_, &QTextBrowser::backward);
  connect(forward, &QPushButton::clicked, browser_, &QTextBrowser::forward);
  connect(home, &QPushButton::clicked, browser_, &QTextBrowser::home);
  connect(browser_, &QTextBrowser::backwardAvailable, back, &QPushButton::setEnabled);
  connect(browser_, &QTextBrowser::forwardAvailable, forward, &QPushButton::setEnabled);
  back->setEnabled(false);
  forward->setEnabled(false);
  connect(browser_, &QTextBrowser::sourceChanged, this, [this] {
    fitPictures();
    setWindowTitle(tr("Chaoreo User Guide — %1")
                       .arg(browser_->documentTitle().isEmpty() ? browser_->source().fileName()
                                                                : browser_->documentTitle()));
  });
  resize(820, 760);
}

bool UserGuideWindow::eventFilter(QObject* watched, QEvent* event) {
  if (watched == browser_->viewport() && event->type() == QEvent::Resize) fitPictures();
  return QDialog::eventFilter(watched, event);
}

void UserGuideWindow::fitPictures() {
  QTextDocument* document = browser_->document();
  const qreal page = browser_->viewport()->width() - 2 * document->documentMargin() -
                     browser_->verticalScrollBar()->sizeHint().width();
  if (page < 50) return;
  for (QTextBlock block = document->begin(); block.isValid(); block = block.next()) {
    for (auto it = block.begin(); !it.atEnd(); ++it) {
      const QTextFragment fragment = it.fragment();
      if (!fragment.charFormat().isImageFormat()) continue;
      QTextImageFormat image = fragment.charFormat().toImageFormat();
      const QString url = browser_->source().resolved(QUrl(image.name())).toString();
      if (!pictureSizes_.contains(url)) {
        QByteArray bytes =
            browser_->loadResource(QTextDocument::ImageResource, QUrl(image.name())).toByteArray();
        QBuffer buffer(&bytes);
        pictureSizes_.insert(url, QImageReader(&buffer).size());
      }
      const QSize natural = pictureSizes_.value(url);
      if (!natural.isValid() || natural.width() <= 0) continue;
      const qreal width = std::min<qreal>(natural.width(), page);
      if (std::abs(image.width() - width) < 0.5) continue;
      image.setWidth(width);
      image.setHeight(natural.height() * width / natural.width());
      QTextCursor cursor(document);
      cursor.setPosition(fragment.position());
      cursor.setPosition(fragment.position() + fragment.length(), QTextCursor::KeepAnchor);
      cursor.setCharFormat(image);
    }
  }
}

void UserGuideWindow::showFor(QWidget* parent) {
  if (auto* open = parent->findChild<UserGuideWindow*>()) {
    open->raise();
    open->activateWindow();
    return;
  }
  const QString folder = userGuideFolder();
  if (folder.isEmpty()) {
    QMessageBox::warning(parent, tr("User Guide Not Installed"),
                         tr("The user guide (share/chaoreo/docs/%1) is not installed beside "
                            "this program.")
                             .arg(kGuidePage));
    return;
  }
  auto* window = new UserGuideWindow(folder, parent);
  window->setAttribute(Qt::WA_DeleteOnClose);
  window->show();
}

}  // namespace chaoreo
