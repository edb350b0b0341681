#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>

#include <cstdio>
#include <optional>
#include <vector>

#include "import_session.hpp"
#include "main_window.hpp"
#include "meko/error.hpp"
#include "meko/faults/kill_point.hpp"
#include "meko/world.hpp"
#include "mesh_pane.hpp"
#include "preview.hpp"

namespace {

// Longest wait for the panes' meshes before a screenshot gives up (ms).
constexpr qint64 screenshotTimeoutMs = 300000;

// Prints prompts instead of showing dialogs: a screenshot run must never block on a question.
QMessageBox::StandardButton printPrompt(const QString&, const QString& text,
                                        QMessageBox::StandardButtons buttons)
{
    std::fprintf(stderr, "meko-editor: %s\n", qPrintable(text));
    for (auto answer : {QMessageBox::Ok, QMessageBox::Discard, QMessageBox::No})
        if (buttons & answer) return answer;
    return QMessageBox::Cancel;
}

bool setAlgorithms(meko::editor::MainWindow& window, const QString& list)
{
    const QStringList names = list.split(',', Qt::SkipEmptyParts);
    if (names.isEmpty()) return false;
    while (window.panes().size() < names.size()) window.addPane(meko::meshgen::Algorithm::greedy);
    while (window.panes().size() > names.size()) window.removeLastPane();
    for (int k = 0; k < names.size(); ++k) {
        const auto algorithm = meko::meshgen::parse_algorithm(names[k].trimmed().toStdString());
        if (!algorithm) {
            std::fprintf(stderr, "meko-editor: --algorithms: unknown algorithm '%s'\n", qPrintable(names[k]));
            return false;
        }
        window.panes()[k]->setAlgorithm(*algorithm);
    }
    return true;
}

// What a screenshot holds in the preview before it simulates, as the mouse would (m).
struct ScreenshotHolds {
    std::vector<meko::Vec2> pins; // Ctrl+clicks
    std::optional<meko::Vec2> dragFrom, dragTo;
};

// `count` numbers separated by commas; empty when the text is not that.
std::optional<std::vector<double>> numbersOf(const QString& text, int count)
{
    const QStringList parts = text.split(',');
    if (parts.size() != count) return std::nullopt;
    std::vector<double> numbers;
    for (const QString& part : parts) {
        bool ok = false;
        numbers.push_back(part.trimmed().toDouble(&ok));
        if (!ok) return std::nullopt;
    }
    return numbers;
}

std::optional<ScreenshotHolds> parseHolds(const QCommandLineParser& parser, const QCommandLineOption& pin,
                                          const QCommandLineOption& drag)
{
    ScreenshotHolds holds;
    for (const QString& value : parser.values(pin)) {
        const auto xy = numbersOf(value, 2);
        if (!xy) {
            std::fprintf(stderr, "meko-editor: --pin: '%s' is not X,Y\n", qPrintable(value));
            return std::nullopt;
        }
        holds.pins.push_back({(*xy)[0], (*xy)[1]});
    }
    if (parser.isSet(drag)) {
        const auto xy = numbersOf(parser.value(drag), 4);
        if (!xy) {
            std::fprintf(stderr, "meko-editor: --drag: '%s' is not X,Y,TX,TY\n",
                         qPrintable(parser.value(drag)));
            return std::nullopt;
        }
        holds.dragFrom = meko::Vec2{(*xy)[0], (*xy)[1]};
        holds.dragTo = meko::Vec2{(*xy)[2], (*xy)[3]};
    }
    return holds;
}

void hold(meko::editor::Preview& preview, const ScreenshotHolds& holds)
{
    for (meko::Vec2 pin : holds.pins) preview.togglePin(pin);
    if (!holds.dragFrom) return;
    preview.startDrag(*holds.dragFrom);
    preview.moveDrag(*holds.dragTo);
}

int takeScreenshot(meko::editor::MainWindow& window, const QString& out, double simulateSeconds,
                   const ScreenshotHolds& holds)
{
    window.show();
    QElapsedTimer clock;
    clock.start();
    QApplication::processEvents();
    while (!window.meshesReady()) {
        if (clock.elapsed() > screenshotTimeoutMs) {
            std::fprintf(stderr, "meko-editor: --screenshot: meshes not ready after %lld s\n",
                         static_cast<long long>(screenshotTimeoutMs / 1000));
            return 1;
        }
        QApplication::processEvents(QEventLoop::AllEvents, 50);
    }
    hold(*window.preview(), holds);
    if (simulateSeconds > 0.0 && window.preview()->world()) {
        const double dt = window.preview()->world()->def().dt;
        for (double t = 0.0; t < simulateSeconds; t += dt) window.preview()->stepOnce();
    }
    QApplication::processEvents();
    if (!window.grab().save(out)) {
        std::fprintf(stderr, "meko-editor: %s: cannot write the screenshot\n", qPrintable(out));
        return 1;
    }
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    try {
        meko::faults::kill_at_point_from_environment(); // for the fault tests: unset, nothing happens
    } catch (const meko::Error& e) {
        std::fprintf(stderr, "meko-editor: %s\n", e.what());
        return 2;
    }
    QApplication app(argc, argv);
    QApplication::setApplicationName("meko-editor");
    QApplication::setOrganizationName("meko");
    QCommandLineParser parser;
    parser.setApplicationDescription("Draw soft-body hulls, compare spring meshes, preview and export.");
    parser.addHelpOption();
    QCommandLineOption screenshot("screenshot", "Lay out the window with FILE, save it to OUT.png and exit.",
                                  "OUT.png");
    QCommandLineOption algorithms("algorithms", "Comma-separated pane algorithms, e.g. greedy,cdt.", "LIST");
    QCommandLineOption simulate("simulate", "With --screenshot: run the preview this long first.", "SECONDS");
    QCommandLineOption size("size", "With --screenshot: the window's size (default 1600x1000).", "WxH");
    QCommandLineOption copies("copies", "Copies of each body stacked in the preview (default 1).", "N");
    QCommandLineOption pin("pin", "With --screenshot: Ctrl+click the preview at X,Y (m) first.", "X,Y");
    QCommandLineOption drag("drag", "With --screenshot: drag the preview from X,Y to TX,TY (m) first.",
                            "X,Y,TX,TY");
    parser.addOption(screenshot);
    parser.addOption(copies);
    parser.addOption(algorithms);
    parser.addOption(simulate);
    parser.addOption(size);
    parser.addOption(pin);
    parser.addOption(drag);
    parser.addPositionalArgument("file", "A .hull.json file to open, or an image or SVG file to import.",
                                 "[FILE]");
    parser.process(app);
    const QStringList files = parser.positionalArguments();
    const bool shooting = parser.isSet(screenshot);

    meko::editor::MainWindow window;
    if (shooting) {
        window.setPrompter(printPrompt);
        // A fixed size, not the screen's: screenshots are the same on every machine.
        const QStringList wh = parser.value(size).split('x');
        const int w = wh.size() == 2 ? wh[0].toInt() : 0;
        const int h = wh.size() == 2 ? wh[1].toInt() : 0;
        if (parser.isSet(size) && (w <= 0 || h <= 0)) {
            std::fprintf(stderr, "meko-editor: --size: '%s' is not WIDTHxHEIGHT\n",
                         qPrintable(parser.value(size)));
            return 1;
        }
        window.resize(parser.isSet(size) ? QSize(w, h) : QSize(1600, 1000));
    }
    if (parser.isSet(algorithms) && !setAlgorithms(window, parser.value(algorithms))) return 1;
    if (!shooting) {
        window.restoreWindowState();
        window.recoverAutosave();
    }
    if (parser.isSet(copies)) {
        bool ok = false;
        const int n = parser.value(copies).toInt(&ok);
        if (!ok || n < 1 || n > meko::editor::Preview::maxCopies) {
            std::fprintf(stderr, "meko-editor: --copies: '%s' is not a whole number in [1, %d]\n",
                         qPrintable(parser.value(copies)), meko::editor::Preview::maxCopies);
            return 1;
        }
        window.preview()->setCopies(n);
    }
    if (!files.isEmpty()) {
        const QString& file = files.front();
        const bool opened =
            meko::editor::isImportFile(file) ? window.importFile(file) : window.openFile(file);
        if (!opened && shooting) return 1;
    }
    if (shooting) {
        bool ok = true;
        const double seconds = parser.isSet(simulate) ? parser.value(simulate).toDouble(&ok) : 0.0;
        if (!ok || seconds < 0.0) {
            std::fprintf(stderr, "meko-editor: --simulate: '%s' is not a non-negative number of seconds\n",
                         qPrintable(parser.value(simulate)));
            return 1;
        }
        const std::optional<ScreenshotHolds> holds = parseHolds(parser, pin, drag);
        if (!holds) return 1;
        return takeScreenshot(window, parser.value(screenshot), seconds, *holds);
    }
    window.show();
    return QApplication::exec();
}
