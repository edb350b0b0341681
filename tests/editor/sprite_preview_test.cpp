// The preview draws a textured body with its picture: a square mapped onto a pure red picture shows
// red pixels with sprites on and none with sprites off (its mesh colours instead), and an untextured
// body is drawn as its mesh either way.
#include <QCheckBox>
#include <QImage>
#include <QTest>

#include "meko/meshgen/meshgen.hpp"
#include "preview.hpp"
#include "preview_scene.hpp"

using namespace meko;
using namespace meko::editor;

namespace {

const QColor spriteRed(255, 0, 0);

// A 1 m square whose 64 x 64 picture covers it exactly.
Asset texturedSquare()
{
    meshgen::HullSource source;
    source.name = "square";
    source.hull = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    source.texture = {"square.png", 64, 64, 1.0 / 64.0, {0.0, 1.0}, 0.0};
    return meshgen::bake(source, meshgen::Algorithm::cdt);
}

int redPixels(const QImage& image)
{
    int count = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) count += QColor(image.pixel(x, y)) == spriteRed;
    return count;
}

} // namespace

class SpritePreviewTest : public QObject {
    Q_OBJECT

private:
    QImage render(Preview& preview)
    {
        auto* scene = preview.findChild<PreviewScene*>();
        return scene ? scene->grab().toImage() : QImage();
    }

private slots:
    void spriteModeDrawsThePicture()
    {
        Preview preview;
        preview.resize(600, 400);
        QImage red(64, 64, QImage::Format_ARGB32);
        red.fill(spriteRed);
        preview.setBodies({texturedSquare()}, {}, {red});
        QVERIFY(preview.spritesShown());
        const int shown = redPixels(render(preview));
        QVERIFY2(shown > 1000, qPrintable(QString::number(shown)));

        preview.findChild<QCheckBox*>("spritesBox")->setChecked(false);
        QVERIFY(!preview.spritesShown());
        QCOMPARE(redPixels(render(preview)), 0);
    }

    void bodyWithoutPictureIsDrawnAsItsMesh()
    {
        Preview preview;
        preview.resize(600, 400);
        preview.setBodies({texturedSquare()}, {}, {});
        QCOMPARE(redPixels(render(preview)), 0);
    }
};

QTEST_MAIN(SpritePreviewTest)
#include "sprite_preview_test.moc"
