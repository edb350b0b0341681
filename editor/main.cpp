#include <QApplication>
#include <QCommandLineParser>

#include "main_window.hpp"

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    QApplication::setApplicationName("meko-editor");
    QApplication::setOrganizationName("meko");
    QCommandLineParser parser;
    parser.setApplicationDescription("Draw soft-body hulls, compare spring meshes, preview and export.");
    parser.addHelpOption();
    QCommandLineOption screenshot("screenshot", "Lay out the window, save it to OUT.png and exit.",
                                  "OUT.png");
    parser.addOption(screenshot);
    parser.addPositionalArgument("file", "A .hull.json file to open.", "[FILE]");
    parser.process(app);

    meko::editor::MainWindow window;
    if (parser.isSet(screenshot)) {
        window.show();
        QApplication::processEvents();
        return window.grab().save(parser.value(screenshot)) ? 0 : 1;
    }
    window.show();
    return QApplication::exec();
}
