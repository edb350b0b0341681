#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "meko/raster/camera.hpp"
#include "meko/raster/draw.hpp"
#include "meko/render_geometry.hpp"
#include "meko/scene.hpp"
#include "meko/world.hpp"

namespace CLI {
class App;
}

// `meko simulate --frames DIR [--frame-every N] [--size WxH]`: numbered PNG frames drawn by the
// software rasteriser from the runtime's render geometry, and the drawn outline of each body.

namespace meko::cli {

// The command line's frame options.
struct FrameOptions {
    std::optional<std::string> dir; // folder for frame_NNNNNN.png; no frames when empty
    long long every = 1;            // write every N-th frame (frame 0, the start, is always written)
    std::string size = "800x450";   // image size in pixels, WxH
    bool no_sprites = false;        // textured bodies drawn as meshes instead of with their pictures
};

// Registers --frames, --frame-every and --size on `sub`.
void add_frame_options(CLI::App& sub, FrameOptions& options);

// Writes frames of one run; the camera is fixed for the run (obstacles and the bodies' start).
class FrameWriter {
public:
    // Checks the options (throws meko::Error naming the option) and creates the folder.
    FrameWriter(const FrameOptions& options, const Scene& scene, const World& world);

    // Writes frame `frame` (steps taken so far) when it is due.
    void write(const World& world, long long frame);

private:
    FrameOptions mOptions;
    const Scene* mScene;
    int mWidth = 0;
    int mHeight = 0;
    raster::Camera mCamera;
    RenderGeometryBuilder mGeometry;
    raster::Image mImage;
    raster::DrawStyle mStyle;
    std::vector<raster::Image> mPictures;         // one per RenderGeometry::textures entry
    std::vector<const raster::Image*> mPictureOf; // what draw_geometry is given
};

// The drawn outline (shape keeping applied) of every body, as [[x, y], ...] per body.
nlohmann::json drawn_outlines(const World& world);

} // namespace meko::cli
