#pragma once

#include <QUndoCommand>

#include <vector>

#include "meko/vec2.hpp"

namespace meko::editor {

class Document;

// Replaces the hull with a new trace of the imported image or SVG (threshold, tolerance or
// smoothness changed). Retraces of the same setting in a row (typing or stepping in one spin box)
// merge into one undo step; one that gives the same hull is obsolete.
class RetraceHull : public QUndoCommand {
public:
    RetraceHull(Document* document, std::vector<Vec2> hull, const QString& setting);

    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    Document* mDocument;
    std::vector<Vec2> mBefore;
    bool mBeforeClosed;
    std::vector<Vec2> mAfter;
    QString mSetting;
};

} // namespace meko::editor
