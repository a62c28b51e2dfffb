// Issue 18: "Help has no guide". Help > User Guide opens docs/user-guide.md inside the editor,
// with its pictures, and its links lead to the pages they name; one window, raised again.

#include <QAction>
#include <QFile>
#include <QImage>
#include <QMenuBar>
#include <QRegularExpression>
#include <QTest>
#include <QTextBlock>
#include <QTextBrowser>

#include "tests/ui/gui_test_main.h"
#include "tests/ui/support/editor_harness.h"
#include "ui/help/user_guide_window.h"
#include "ui/main_window.h"

using namespace chaoreo;
using namespace chaoreo::testing;  // the editor harness

namespace {

QAction* helpAction(MainWindow& window, const QString& text) {
  for (QAction* menu : window.menuBar()->actions()) {
    if (menu->text().remove('&') != "Help" || !menu->menu()) continue;
    for (QAction* action : menu->menu()->actions()) {
      if (action->text().remove('&') == text) return action;
    }
  }
  return nullptr;
}

}  // namespace

class UserGuideTest : public QObject {
  Q_OBJECT

 private slots:
  void helpOpensTheGuideWithItsPicturesAndLinks() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    QVERIFY(showEditor(window, /*active=*/true));
    QAction* guide = helpAction(window, "User Guide");
    QVERIFY2(guide, "no Help > User Guide");
    guide->trigger();
    UserGuideWindow* shown = nullptr;
    QVERIFY(QTest::qWaitFor([&] { return (shown = window.findChild<UserGuideWindow*>()); }, 2000));
    QVERIFY(QTest::qWaitForWindowExposed(shown));
    QTextBrowser* browser = shown->browser();
    QVERIFY2(browser->toPlainText().startsWith("Chaoreo user guide"),
             qPrintable(browser->toPlainText().left(200)));

    // Every picture and page the guide refers to is there, and the pictures decode.
    const QString folder = userGuideFolder();
    QFile page(folder + "/user-guide.md");
    QVERIFY(page.open(QIODevice::ReadOnly));
    const QString markdown = QString::fromUtf8(page.readAll());
    int pictures = 0;
    int pages = 0;
    for (const auto& match : QRegularExpression(R"(\]\(([^)#:]+)\))").globalMatch(markdown)) {
      const QString target = match.captured(1);
      QVERIFY2(QFile::exists(folder + "/" + target), qPrintable(target + " is missing"));
      if (target.endsWith(".png")) {
        ++pictures;
        const QVariant data = browser->loadResource(QTextDocument::ImageResource, QUrl(target));
        QImage image;
        if (data.canConvert<QByteArray>()) image.loadFromData(data.toByteArray());
        if (image.isNull()) image = data.value<QImage>();
        QVERIFY2(image.width() > 100, qPrintable(target + " does not load as a picture"));
      } else {
        ++pages;
      }
    }
    QVERIFY(pictures >= 3);
    QVERIFY(pages >= 5);
    // The screenshots (1200-1600 px) are shown at most as wide as the page: nothing cut off.
    int shownPictures = 0;
    for (QTextBlock block = browser->document()->begin(); block.isValid(); block = block.next()) {
      for (auto it = block.begin(); !it.atEnd(); ++it) {
        if (!it.fragment().charFormat().isImageFormat()) continue;
        ++shownPictures;
        const QTextImageFormat image = it.fragment().charFormat().toImageFormat();
        QVERIFY2(image.width() > 100 && image.width() <= browser->viewport()->width(),
                 qPrintable(QString("%1 shown %2 px wide in a %3 px page")
                                .arg(image.name())
                                .arg(image.width())
                                .arg(browser->viewport()->width())));
      }
    }
    QCOMPARE(shownPictures, pictures);

    // A link opens its page (Markdown too), and Back returns to the guide.
    browser->setSource(QUrl("editor.md"));
    QVERIFY2(browser->source().fileName() == "editor.md", qPrintable(browser->source().toString()));
    QVERIFY2(!browser->toPlainText().startsWith("Chaoreo user guide"),
             qPrintable(browser->toPlainText().left(200)));
    QVERIFY(!browser->toPlainText().contains("](images/"));  // read as Markdown, not as text
    QVERIFY(browser->isBackwardAvailable());
    browser->backward();
    QVERIFY(browser->toPlainText().startsWith("Chaoreo user guide"));

    // Asked again, the open guide comes forward: one window.
    guide->trigger();
    QCOMPARE(window.findChildren<UserGuideWindow*>().size(), 1);
  }
};

CHAOREO_GUI_TEST_MAIN(UserGuideTest)
#include "user_guide_test.moc"
