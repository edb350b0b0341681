#include "main_window.hpp"

#include <QLabel>

namespace meko::editor {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent)
{
    setWindowTitle("meko editor");
    auto* label = new QLabel("meko-editor: the hull canvas and mesh panes are not built yet.", this);
    label->setAlignment(Qt::AlignCenter);
    setCentralWidget(label);
    resize(1280, 800);
}

} // namespace meko::editor
