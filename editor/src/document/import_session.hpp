#pragma once

#include <QImage>
#include <QRectF>
#include <QString>

#include <memory>
#include <optional>
#include <string>

#include "meko/import/import.hpp"
#include "texture_link.hpp"

namespace meko::editor {

// An image or SVG file being imported. The decoded pixels (or the SVG text) are kept, so that a
// change of threshold, tolerance or smoothness retraces at once, at the scale chosen by the first
// trace (the shape 1 m across), and the file is shown as an underlay behind the hull.
class ImportSession {
public:
    // Reads and traces `path` with `options`; throws meko::Error naming the file on bad input.
    static std::unique_ptr<ImportSession> open(const QString& path, const import::TraceOptions& options);

    const QString& path() const { return mPath; }
    bool isSvg() const { return mSvgText.has_value(); }
    const char* unit() const { return mUnit; }
    double scale() const { return mScale; }

    // The largest outer contour traced with `options` as a counter-clockwise hull in scene units
    // (the hull named after the file); throws meko::Error when it is no valid hull.
    meshgen::HullSource trace(const import::TraceOptions& options);
    // Holes the last trace dropped.
    std::size_t holesDropped() const { return mHolesDropped; }

    // The picture the hull lies on, to record in the document: the image itself, or an SVG's
    // rendering (written to renderingFolder()).
    const TextureLink& textureLink() const { return mLink; }

    // The picture behind the hull, and the scene rectangle it covers: x from left() to right(), y
    // (up) from top() to bottom() in QRectF's terms, i.e. top() is the lowest y.
    const QImage& underlay() const { return mUnderlay; }
    QRectF underlayRect() const;

private:
    ImportSession() = default;
    import::Outlines outlines(const import::TraceOptions& options) const;
    void makeUnderlay(const import::Outlines& first);
    TextureLink linkTo(const import::Outlines& first) const;

    QString mPath;
    std::string mName;
    std::optional<std::string> mSvgText;
    import::Coverage mCoverage;
    const char* mUnit = "pixel";
    double mScale = 0.0;
    std::size_t mHolesDropped = 0;
    QImage mUnderlay;
    TextureLink mLink;
    QRectF mUnderlayRect; // in input units
};

// True for file names the editor imports (PNG, JPEG, BMP, TGA, GIF, SVG).
bool isImportFile(const QString& path);

} // namespace meko::editor
