#include "import_session.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QPainter>
#include <QPainterPath>
#include <QStringList>

#include <algorithm>

#include "meko/error.hpp"
#include "meko/internal/file_io.hpp"

namespace meko::editor {
namespace {

constexpr int svgUnderlayPixels = 1024; // longest side of the picture drawn for an SVG

std::vector<std::byte> readBytes(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        throw Error(path.toStdString(), "", "cannot be read: " + file.errorString().toStdString());
    const QByteArray data = file.readAll();
    std::vector<std::byte> bytes(static_cast<std::size_t>(data.size()));
    std::transform(data.begin(), data.end(), bytes.begin(), [](char c) { return static_cast<std::byte>(c); });
    return bytes;
}

// The coverage as a grey picture, for images Qt cannot read itself.
QImage coverageImage(const import::Coverage& coverage)
{
    QImage image(coverage.width, coverage.height, QImage::Format_ARGB32);
    for (int y = 0; y < coverage.height; ++y)
        for (int x = 0; x < coverage.width; ++x)
            image.setPixel(x, y, qRgba(60, 60, 60, static_cast<int>(255.0f * coverage.at(x, y))));
    return image;
}

// Every outer contour of an SVG, filled, in a picture of the contours' bounding box.
QImage outlinesImage(const std::vector<import::Outline>& outlines, QRectF bounds)
{
    const double pixelsPerUnit = svgUnderlayPixels / std::max(bounds.width(), bounds.height());
    QImage image(std::max(1, static_cast<int>(bounds.width() * pixelsPerUnit)),
                 std::max(1, static_cast<int>(bounds.height() * pixelsPerUnit)), QImage::Format_ARGB32);
    image.fill(Qt::transparent);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    QPainterPath path;
    for (const import::Outline& outline : outlines) {
        QPolygonF polygon;
        for (const Vec2 p : outline)
            polygon << QPointF((p.x - bounds.left()) * pixelsPerUnit,
                               (bounds.bottom() - p.y) * pixelsPerUnit);
        path.addPolygon(polygon);
        path.closeSubpath();
    }
    painter.fillPath(path, QColor(60, 60, 60));
    return image;
}

QRectF boundsOf(const std::vector<import::Outline>& outlines)
{
    double minX = 1e300, minY = 1e300, maxX = -1e300, maxY = -1e300;
    for (const auto& outline : outlines)
        for (const Vec2 p : outline) {
            minX = std::min(minX, p.x), maxX = std::max(maxX, p.x);
            minY = std::min(minY, p.y), maxY = std::max(maxY, p.y);
        }
    return QRectF(QPointF(minX, minY), QPointF(maxX, maxY));
}

} // namespace

std::unique_ptr<ImportSession> ImportSession::open(const QString& path, const import::TraceOptions& options)
{
    std::unique_ptr<ImportSession> session(new ImportSession);
    session->mPath = path;
    const std::string source = path.toStdString();
    const std::vector<std::byte> bytes = readBytes(path);
    if (import::looks_like_svg(bytes))
        session->mSvgText.emplace(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    else
        session->mCoverage = import::decode_image(bytes, source);
    session->mName = QFileInfo(path).fileName().section('.', 0, 0).toStdString();
    if (session->mName.empty()) session->mName = "imported";
    const import::Outlines first = session->outlines(options);
    session->mUnit = first.unit;
    session->makeUnderlay(first);
    import::ImportOptions chosen;
    chosen.trace = options;
    session->mScale = import::make_hulls(first, chosen, source, session->mName).scale;
    session->mLink = session->linkTo(first);
    return session;
}

import::Outlines ImportSession::outlines(const import::TraceOptions& options) const {
    const std::string source = mPath.toStdString();
if (mSvgText) return import::parse_svg(*mSvgText, options, source);
return import::trace_coverage(mCoverage, options, source);
} // namespace meko::editor

TextureLink ImportSession::linkTo(const import::Outlines& first) const
{
    const std::string source = mPath.toStdString();
    import::Outlines framed = first;
    TextureLink link{{}, QFileInfo(mPath).absolutePath(), false};
    std::string image = QFileInfo(mPath).fileName().toStdString();
    if (isSvg()) {
        const import::PlacedPicture placed =
            import::render_svg_picture(*mSvgText, first.grid, import::default_texture_size, source);
        framed.frame = placed.frame;
        link.folder = renderingFolder();
        link.rendered = true;
        image = mName + ".png";
        write_file_atomically(
            std::filesystem::path(QDir(link.folder).filePath(QString::fromStdString(image)).toStdString()),
            import::encode_png(placed.picture));
    }
    import::ImportOptions chosen;
    chosen.scale = mScale;
    link.texture = import::make_hulls(framed, chosen, source, mName).texture;
    link.texture.image = image;
    return link;
}

meshgen::HullSource ImportSession::trace(const import::TraceOptions& options)
{
    const import::Outlines found = outlines(options);
    import::ImportOptions chosen;
    chosen.trace = options;
    chosen.scale = mScale;
    import::Imported imported = import::make_hulls(found, chosen, mPath.toStdString(), mName);
    mHolesDropped = imported.holes_dropped;
    return std::move(imported.hulls.front());
}

void ImportSession::makeUnderlay(const import::Outlines& first)
{
    if (isSvg()) {
        mUnderlayRect = boundsOf(first.outer);
        mUnderlay = outlinesImage(first.outer, mUnderlayRect);
    } else {
        mUnderlay = QImage(mPath);
        if (mUnderlay.isNull() || mUnderlay.width() != mCoverage.width ||
            mUnderlay.height() != mCoverage.height)
            mUnderlay = coverageImage(mCoverage);
        mUnderlayRect = QRectF(0.0, 0.0, mCoverage.width, mCoverage.height);
    }
}

QRectF ImportSession::underlayRect() const
{
    return QRectF(mUnderlayRect.topLeft() * mScale, mUnderlayRect.size() * mScale);
}

bool isImportFile(const QString& path)
{
    static const QStringList suffixes{"png", "jpg", "jpeg", "bmp", "tga", "gif", "svg"};
    return suffixes.contains(QFileInfo(path).suffix().toLower());
}

} // namespace meko::editor
