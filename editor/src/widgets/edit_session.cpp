#include "edit_session.hpp"

#include <QAbstractSpinBox>

#include <memory>

namespace meko::editor {
namespace {

int nextSession()
{
    static int last = 0;
    return ++last;
}

} // namespace

std::function<int()> trackEditSessions(QAbstractSpinBox* box)
{
    auto current = std::make_shared<int>(nextSession());
    QObject::connect(box, &QAbstractSpinBox::editingFinished, box, [current] { *current = nextSession(); });
    return [current] { return *current; };
}

} // namespace meko::editor
