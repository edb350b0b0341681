#pragma once

#include <QUndoCommand>

namespace meko::editor {

class Document;

// Closes (joins the last vertex to the first) or reopens the hull.
class CloseHull : public QUndoCommand {
public:
    CloseHull(Document* document, bool closed);

    void redo() override;
    void undo() override;

private:
    Document* mDocument;
    bool mClosed;
};

} // namespace meko::editor
