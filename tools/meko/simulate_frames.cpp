#include "simulate_frames.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <vector>

#include "meko/error.hpp"
#include "meko/raster/png.hpp"
#include "meko/raster/texture.hpp"

namespace meko::cli {
namespace {

constexpr int min_side = 16;
constexpr int max_side = 8192;

void parse_size(const std::string& text, int& width, int& height)
{
    char tail = 0;
    if (std::sscanf(text.c_str(), "%dx%d%c", &width, &height, &tail) != 2 || width < min_side ||
        height < min_side || width > max_side || height > max_side)
        throw Error("--size", "", "expected WxH with sides in [16, 8192], got '" + text + "'");
}

std::vector<std::vector<Vec2>> sensor_polylines(const Scene& scene)
{
    std::vector<std::vector<Vec2>> out;
    for (const SceneSensor& sensor : scene.sensors) out.push_back(sensor.points);
    return out;
}

// The scene rectangle a run shows: obstacles, sensors and the bodies where they start.
std::array<Vec2, 2> run_bounds(const World& world, const Scene& scene, const RenderGeometry& geometry)
{
    std::vector<Vec2> points = geometry.particles;
    for (const auto& polyline : raster::obstacle_polylines(world.obstacles()))
        points.insert(points.end(), polyline.begin(), polyline.end());
    for (const SceneSensor& sensor : scene.sensors)
        points.insert(points.end(), sensor.points.begin(), sensor.points.end());
    return raster::bounds_of(points);
}

} // namespace

void add_frame_options(CLI::App& sub, FrameOptions& options)
{
    sub.add_option("--frames", options.dir, "write PNG frames (frame_NNNNNN.png) into this folder");
    sub.add_option("--frame-every", options.every, "with --frames: write every N-th frame (default 1)");
    sub.add_option("--size", options.size, "with --frames: image size WxH in pixels (default 800x450)");
    sub.add_flag("--no-sprites", options.no_sprites,
                 "with --frames: draw textured bodies as meshes, not with their pictures");
}

FrameWriter::FrameWriter(const FrameOptions& options, const Scene& scene, const World& world)
    : mOptions(options), mScene(&scene)
{
    if (mOptions.every < 1)
        throw Error("--frame-every", "", "must be >= 1, got " + std::to_string(mOptions.every));
    parse_size(mOptions.size, mWidth, mHeight);
    if (!mOptions.dir) return;
    const std::filesystem::path dir(*mOptions.dir);
    std::error_code error;
    std::filesystem::create_directories(dir, error);
    if (!std::filesystem::is_directory(dir))
        throw Error(dir.string(), "--frames", "cannot create the folder");
    mGeometry.add_world(world);
    const auto bounds = run_bounds(world, scene, mGeometry.geometry());
    mCamera = raster::fit_camera(bounds[0], bounds[1], mWidth, mHeight, 12.0);
    mImage = raster::Image(mWidth, mHeight);
    if (mOptions.no_sprites) return;
    const RenderGeometry& g = mGeometry.geometry();
    mPictures = raster::read_textures(g.textures, raster::texture_folders(scene, world, g));
    for (const raster::Image& picture : mPictures) mPictureOf.push_back(&picture);
}

void FrameWriter::write(const World& world, long long frame)
{
    if (!mOptions.dir || frame % mOptions.every != 0) return;
    mGeometry.update(world);
    raster::Painter painter(mImage, mCamera);
    painter.clear(mStyle);
    painter.draw_obstacles(raster::obstacle_polylines(world.obstacles()), mStyle);
    raster::DrawStyle sensors = mStyle;
    sensors.obstacle = mStyle.sensor;
    sensors.obstacle_width = 0.6 * mStyle.obstacle_width;
    painter.draw_obstacles(sensor_polylines(*mScene), sensors);
    painter.draw_geometry(mGeometry.geometry(), mStyle, mPictureOf);
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06lld.png", frame);
    raster::write_png(std::filesystem::path(*mOptions.dir) / name, mImage);
}

nlohmann::json drawn_outlines(const World& world)
{
    RenderGeometryBuilder builder;
    builder.add_world(world);
    const RenderGeometry& g = builder.geometry();
    nlohmann::json outlines = nlohmann::json::array();
    for (const BodyRenderRange& body : g.bodies) {
        nlohmann::json points = nlohmann::json::array();
        for (std::uint32_t k = 0; k < body.outline_point_count; ++k) {
            const Vec2 p = g.outline[body.first_outline_point + k];
            points.push_back(nlohmann::json::array({p.x, p.y}));
        }
        outlines.push_back(std::move(points));
    }
    return outlines;
}

} // namespace meko::cli
