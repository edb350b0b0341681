#pragma once

#include <functional>

class QAbstractSpinBox;

namespace meko::editor {

// Numbers the editing sessions of a spin box: a session lasts until the box loses focus or Enter is
// pressed (editingFinished), so that the commands of one session can merge into one undo step.
// Returns the current session's number (unique over all boxes).
std::function<int()> trackEditSessions(QAbstractSpinBox* box);

} // namespace meko::editor
