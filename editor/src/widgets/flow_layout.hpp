#pragma once

#include <QLayout>
#include <QList>

namespace meko::editor {

// Lays its items out left to right and starts a new row when the next one does not fit, so that a
// row of controls narrows to its widest item instead of widening the window (pane and preview
// controls). Has a height for each width; its minimum width is its widest item's.
class FlowLayout : public QLayout {
public:
    explicit FlowLayout(QWidget* parent = nullptr, int spacing = 6);
    ~FlowLayout() override;

    // Puts `widgets` side by side in a container that flows as one item (a label and its field).
    static QWidget* group(std::initializer_list<QWidget*> widgets);

    void addItem(QLayoutItem* item) override;
    int count() const override { return static_cast<int>(mItems.size()); }
    QLayoutItem* itemAt(int index) const override { return mItems.value(index); }
    QLayoutItem* takeAt(int index) override;
    Qt::Orientations expandingDirections() const override { return {}; }
    bool hasHeightForWidth() const override { return true; }
    int heightForWidth(int width) const override { return arrange(QRect(0, 0, width, 0), false); }
    QSize minimumSize() const override;
    QSize sizeHint() const override;
    void setGeometry(const QRect& rect) override;

private:
    // Places the items in `rect` (only measures when `apply` is false); returns the height used.
    int arrange(const QRect& rect, bool apply) const;

    QList<QLayoutItem*> mItems;
    int mSpacing;
};

} // namespace meko::editor
