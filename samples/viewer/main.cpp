// meko-viewer: the minimal OpenGL 3.3 program that runs a meko scene and draws it from the runtime's
// render geometry (textured bodies as their sprites; the others as fill triangles, springs by kind
// and drawn outline). Copy it into your game.
//
//   meko-viewer SCENE.scene.json [--size WxH] [--no-sprites] [--frames N --screenshot OUT.png]
//   keys: space = pause / resume, S = one step while paused, R = reset, T = sprites / meshes, Esc = quit
// GLFW must not include the legacy <GL/gl.h>: gl.hpp brings the core profile header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "gl.hpp"
#include "meko/palette/spring_palette.hpp"
#include "meko/raster/camera.hpp"
#include "meko/raster/draw.hpp"
#include "meko/raster/png.hpp"
#include "meko/raster/texture.hpp"
#include "meko/render_geometry.hpp"
#include "meko/scene.hpp"
#include "meko/world.hpp"

namespace {

constexpr double frame_seconds = 1.0 / 60.0;

const char* vertex_shader = R"(#version 330 core
layout(location = 0) in vec2 position; // scene metres
uniform vec4 transform;                // xy: scale to clip space, zw: offset
void main() { gl_Position = vec4(position * transform.xy + transform.zw, 0.0, 1.0); }
)";

const char* fragment_shader = R"(#version 330 core
uniform vec4 color;
out vec4 fragment;
void main() { fragment = color; }
)";

// Sprites: the picture at each point's texture coordinate (premultiplied by its alpha on upload).
const char* sprite_vertex_shader = R"(#version 330 core
layout(location = 0) in vec2 position; // scene metres
layout(location = 1) in vec2 uv;       // texture coordinate, v down from the picture's top row
uniform vec4 transform;
out vec2 texture_coordinate;
void main()
{
    texture_coordinate = uv;
    gl_Position = vec4(position * transform.xy + transform.zw, 0.0, 1.0);
}
)";

const char* sprite_fragment_shader = R"(#version 330 core
in vec2 texture_coordinate;
uniform sampler2D picture;
out vec4 fragment;
void main() { fragment = texture(picture, texture_coordinate); }
)";

struct Options {
    std::string scene;
    int width = 960;
    int height = 600;
    int frames = 0; // 0: run until the window closes
    std::string screenshot;
    bool sprites = true; // textured bodies drawn with their pictures
};

Options parse_options(int argc, char** argv)
{
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        const bool has_value = i + 1 < argc;
        if (arg == "--frames" && has_value) {
            o.frames = std::atoi(argv[++i]);
        } else if (arg == "--no-sprites") {
            o.sprites = false;
        } else if (arg == "--screenshot" && has_value) {
            o.screenshot = argv[++i];
        } else if (arg == "--size" && has_value) {
            if (std::sscanf(argv[++i], "%dx%d", &o.width, &o.height) != 2 || o.width <= 0 || o.height <= 0)
                throw std::runtime_error("--size: expected WxH, got " + std::string(argv[i]));
        } else if (o.scene.empty() && arg.rfind("--", 0) != 0) {
            o.scene = arg;
        } else {
            throw std::runtime_error("unknown or incomplete argument " + arg);
        }
    }
    if (o.scene.empty())
        throw std::runtime_error("usage: meko-viewer SCENE.scene.json [--size WxH] [--no-sprites] [--frames "
                                 "N --screenshot OUT.png]");
    if (!o.screenshot.empty() && o.frames <= 0)
        throw std::runtime_error("--screenshot needs --frames N (N > 0)");
    return o;
}

GLuint compile_program(const viewer::Gl& gl, const char* vertex_source, const char* fragment_source)
{
    const auto compile = [&gl](GLenum type, const char* source) {
        const GLuint shader = gl.CreateShader(type);
        gl.ShaderSource(shader, 1, &source, nullptr);
        gl.CompileShader(shader);
        GLint ok = 0;
        gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
        if (!ok) {
            char log[1024];
            gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
            throw std::runtime_error(std::string("shader: ") + log);
        }
        return shader;
    };
    const GLuint program = gl.CreateProgram();
    gl.AttachShader(program, compile(GL_VERTEX_SHADER, vertex_source));
    gl.AttachShader(program, compile(GL_FRAGMENT_SHADER, fragment_source));
    gl.LinkProgram(program);
    GLint ok = 0;
    gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) throw std::runtime_error("shader program does not link");
    return program;
}

// A vertex array over one buffer of meko::Vec2 (two doubles per vertex, converted to float by GL).
struct VertexStream {
    GLuint vao = 0;
    GLuint vbo = 0;
};

VertexStream make_stream(const viewer::Gl& gl, const std::vector<meko::Vec2>& points, GLenum usage)
{
    VertexStream s;
    gl.GenVertexArrays(1, &s.vao);
    gl.BindVertexArray(s.vao);
    gl.GenBuffers(1, &s.vbo);
    gl.BindBuffer(GL_ARRAY_BUFFER, s.vbo);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(points.size() * sizeof(meko::Vec2)), points.data(),
                  usage);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 2, GL_DOUBLE, GL_FALSE, sizeof(meko::Vec2), nullptr);
    return s;
}

GLuint make_indices(const viewer::Gl& gl, const std::vector<std::uint32_t>& indices)
{
    GLuint ebo = 0;
    gl.GenBuffers(1, &ebo);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
                  indices.data(), GL_STATIC_DRAW);
    return ebo;
}

// One picture as a texture, premultiplied by its alpha (so that filtering does not darken its rim).
GLuint upload_picture(const viewer::Gl& gl, const meko::raster::Image& picture)
{
    std::vector<std::uint8_t> rgba;
    rgba.reserve(picture.pixels().size() * 4);
    for (const meko::raster::Rgba p : picture.pixels()) {
        for (const int c : {p.r, p.g, p.b}) rgba.push_back(static_cast<std::uint8_t>((c * p.a + 127) / 255));
        rgba.push_back(p.a);
    }
    GLuint texture = 0;
    gl.GenTextures(1, &texture);
    gl.BindTexture(GL_TEXTURE_2D, texture);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, picture.width(), picture.height(), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                  rgba.data());
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return texture;
}

// Everything on the GPU for one loaded world: the topology is uploaded once, positions every frame.
struct GpuScene {
    VertexStream particles, outline, obstacles, sprites;
    GLuint sprite_coords = 0, sprite_triangles = 0;
    std::vector<GLuint> pictures; // one per RenderGeometry::textures entry
    GLuint fill = 0;
    GLuint springs[meko::spring_kind_count] = {};
    std::vector<GLint> obstacle_first; // solid obstacles (as the world has them now), then sensors
    std::vector<GLsizei> obstacle_count;
    std::size_t solid_polylines = 0;
    bool moving = false; // the scene has kinematic obstacles: their points are uploaded every frame
};

// The world's solid obstacles where they are now, then the scene's sensors, as polylines.
std::vector<std::vector<meko::Vec2>> obstacle_lines(const meko::World& world, const meko::Scene& scene)
{
    std::vector<std::vector<meko::Vec2>> lines = meko::raster::obstacle_polylines(world.obstacles());
    for (const meko::SceneSensor& sensor : scene.sensors) lines.push_back(sensor.points);
    return lines;
}

std::vector<meko::Vec2> flattened(const std::vector<std::vector<meko::Vec2>>& lines)
{
    std::vector<meko::Vec2> points;
    for (const auto& line : lines) points.insert(points.end(), line.begin(), line.end());
    return points;
}

GpuScene upload(const viewer::Gl& gl, const meko::RenderGeometry& g, const meko::Scene& scene,
                const meko::World& world, std::span<const meko::raster::Image> pictures)
{
    GpuScene s;
    // Sprites: positions every frame (attribute 0), texture coordinates once (attribute 1).
    s.sprites = make_stream(gl, g.sprite_points, GL_DYNAMIC_DRAW);
    gl.GenBuffers(1, &s.sprite_coords);
    gl.BindBuffer(GL_ARRAY_BUFFER, s.sprite_coords);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.sprite_coords.size() * sizeof(meko::Vec2)),
                  g.sprite_coords.data(), GL_STATIC_DRAW);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 2, GL_DOUBLE, GL_FALSE, sizeof(meko::Vec2), nullptr);
    s.sprite_triangles = make_indices(gl, g.sprite_indices);
    for (const meko::raster::Image& picture : pictures) s.pictures.push_back(upload_picture(gl, picture));
    s.particles = make_stream(gl, g.particles, GL_DYNAMIC_DRAW);
    s.fill = make_indices(gl, g.fill_indices);
    for (int kind = 0; kind < meko::spring_kind_count; ++kind)
        s.springs[kind] = make_indices(gl, g.spring_indices[kind]);
    s.outline = make_stream(gl, g.outline, GL_DYNAMIC_DRAW);
    const auto lines = obstacle_lines(world, scene);
    GLint first = 0;
    for (const auto& line : lines) {
        s.obstacle_first.push_back(first);
        s.obstacle_count.push_back(static_cast<GLsizei>(line.size()));
        first += static_cast<GLint>(line.size());
    }
    s.solid_polylines = lines.size() - scene.sensors.size();
    s.moving = !scene.kinematic_obstacles.empty();
    s.obstacles = make_stream(gl, flattened(lines), s.moving ? GL_DYNAMIC_DRAW : GL_STATIC_DRAW);
    return s;
}

// Kinematic obstacles move: their points again (the same count every frame).
void update_obstacles(const viewer::Gl& gl, const GpuScene& s, const meko::World& world,
                      const meko::Scene& scene)
{
    if (!s.moving) return;
    const std::vector<meko::Vec2> points = flattened(obstacle_lines(world, scene));
    gl.BindBuffer(GL_ARRAY_BUFFER, s.obstacles.vbo);
    gl.BufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(points.size() * sizeof(meko::Vec2)),
                     points.data());
}

void update_positions(const viewer::Gl& gl, const GpuScene& s, const meko::RenderGeometry& g)
{
    gl.BindBuffer(GL_ARRAY_BUFFER, s.particles.vbo);
    gl.BufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(g.particles.size() * sizeof(meko::Vec2)),
                     g.particles.data());
    gl.BindBuffer(GL_ARRAY_BUFFER, s.outline.vbo);
    gl.BufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(g.outline.size() * sizeof(meko::Vec2)),
                     g.outline.data());
    gl.BindBuffer(GL_ARRAY_BUFFER, s.sprites.vbo);
    gl.BufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(g.sprite_points.size() * sizeof(meko::Vec2)),
                     g.sprite_points.data());
}

// The two shader programs and their uniforms.
struct Programs {
    GLuint flat = 0, sprite = 0;
    GLint color = -1, flat_transform = -1, sprite_transform = -1, picture = -1;
};

// Whether a body is drawn as its sprite: it has a picture, and sprites are on.
bool as_sprite(const GpuScene& s, const meko::BodyRenderRange& body, bool sprites)
{
    return sprites && body.texture < s.pictures.size();
}

const void* index_offset(std::uint32_t first)
{
    return reinterpret_cast<const void*>(static_cast<std::uintptr_t>(first) * sizeof(std::uint32_t));
}

// Every textured body: its triangles (fill and skirt) with its picture, premultiplied "over".
void draw_sprites(const viewer::Gl& gl, const GpuScene& s, const meko::RenderGeometry& g, const Programs& p)
{
    gl.UseProgram(p.sprite);
    gl.Uniform1i(p.picture, 0);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    gl.BindVertexArray(s.sprites.vao);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, s.sprite_triangles);
    for (const meko::BodyRenderRange& body : g.bodies) {
        if (!as_sprite(s, body, true)) continue;
        gl.BindTexture(GL_TEXTURE_2D, s.pictures[body.texture]);
        gl.DrawElements(GL_TRIANGLES, static_cast<GLsizei>(body.sprite_index_count), GL_UNSIGNED_INT,
                        index_offset(body.first_sprite_index));
    }
    gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    gl.UseProgram(p.flat);
}

void draw(const viewer::Gl& gl, const GpuScene& s, const meko::RenderGeometry& g, const Programs& p,
          bool sprites)
{
    const GLint color = p.color;
    gl.ClearColor(0.96f, 0.955f, 0.93f, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.Uniform4f(color, 0.27f, 0.27f, 0.3f, 1.0f);
    gl.BindVertexArray(s.obstacles.vao);
    for (std::size_t k = 0; k < s.obstacle_first.size(); ++k) {
        if (k == s.solid_polylines) gl.Uniform4f(color, 0.88f, 0.55f, 0.12f, 1.0f); // sensors
        gl.DrawArrays(GL_LINE_STRIP, s.obstacle_first[k], s.obstacle_count[k]);
    }
    if (sprites) draw_sprites(gl, s, g, p);

    // Fill triangles and springs index the particle buffer: each body's range of each.
    gl.BindVertexArray(s.particles.vao);
    // Colours from meko::palette, the table the editor and `meko bake --preview` draw with.
    const auto set_colour = [&](meko::palette::Colour c) {
        gl.Uniform4f(color, c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, c.a / 255.0f);
    };
    for (const meko::BodyRenderRange& body : g.bodies) {
        if (as_sprite(s, body, sprites)) continue;
        gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, s.fill);
        set_colour(meko::palette::triangle_fill);
        gl.DrawElements(GL_TRIANGLES, static_cast<GLsizei>(body.fill_index_count), GL_UNSIGNED_INT,
                        index_offset(body.first_fill_index));
        for (int kind = meko::spring_kind_count - 1; kind >= 0; --kind) {
            gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, s.springs[kind]);
            set_colour(meko::palette::spring_colour(static_cast<meko::SpringKind>(kind)));
            gl.DrawElements(GL_LINES, static_cast<GLsizei>(body.spring_index_count[kind]), GL_UNSIGNED_INT,
                            index_offset(body.first_spring_index[kind]));
        }
    }

    // The drawn outline (bent springs when a body keeps its perimeter or area): one loop per body.
    gl.BindVertexArray(s.outline.vao);
    gl.Uniform4f(color, 0.1f, 0.24f, 0.43f, 1.0f);
    for (const meko::BodyRenderRange& body : g.bodies)
        if (!as_sprite(s, body, sprites))
            gl.DrawArrays(GL_LINE_LOOP, static_cast<GLint>(body.first_outline_point),
                          static_cast<GLsizei>(body.outline_point_count));
}

void write_screenshot(const viewer::Gl& gl, int width, int height, const std::string& path)
{
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width) * height * 4);
    gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    meko::raster::Image image(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const std::uint8_t* p =
                &rgba[(static_cast<std::size_t>(height - 1 - y) * width + x) * 4]; // GL rows go up
            image.at(x, y) = {p[0], p[1], p[2], 255};
        }
    }
    meko::raster::write_png(path, image);
}

// The rectangle to show: the obstacles and the bodies where they start (m).
std::pair<meko::Vec2, meko::Vec2> scene_bounds(const meko::Scene& scene, const meko::RenderGeometry& g)
{
    std::vector<meko::Vec2> points = g.particles;
    for (const auto& polyline : scene.obstacles)
        points.insert(points.end(), polyline.begin(), polyline.end());
    for (const meko::SceneSensor& sensor : scene.sensors)
        points.insert(points.end(), sensor.points.begin(), sensor.points.end());
    for (const meko::SceneKinematicObstacle& o : scene.kinematic_obstacles)
        for (const meko::Vec2 p : o.points) points.push_back(meko::scene_placement(o, 0.0).position + p);
    meko::Vec2 lo = points.empty() ? meko::Vec2{} : points.front();
    meko::Vec2 hi = lo;
    for (const meko::Vec2 p : points) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
    return {lo, hi};
}

// Sets the clip-space transform that fits `bounds` into a width x height framebuffer, aspect kept.
void set_camera(const viewer::Gl& gl, GLint transform, std::pair<meko::Vec2, meko::Vec2> bounds, int width,
                int height)
{
    if (transform < 0) return;
    const meko::raster::Camera c = meko::raster::fit_camera(bounds.first, bounds.second, width, height, 20.0);
    const double sx = 2.0 * c.pixels_per_metre / width;
    const double sy = 2.0 * c.pixels_per_metre / height;
    gl.Uniform4f(transform, static_cast<float>(sx), static_cast<float>(sy),
                 static_cast<float>(-c.world_center.x * sx), static_cast<float>(-c.world_center.y * sy));
}

struct Controls {
    bool paused = false;
    bool step = false;
    bool reset = false;
    bool sprites = true;
};

void on_key(GLFWwindow* window, int key, int, int action, int)
{
    if (action != GLFW_PRESS) return;
    auto* controls = static_cast<Controls*>(glfwGetWindowUserPointer(window));
    if (key == GLFW_KEY_SPACE) controls->paused = !controls->paused;
    if (key == GLFW_KEY_S) controls->step = true;
    if (key == GLFW_KEY_R) controls->reset = true;
    if (key == GLFW_KEY_T) controls->sprites = !controls->sprites;
    if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(window, GLFW_TRUE);
}

// The ids of a freshly loaded scene's bodies, in scene order.
std::vector<meko::BodyId> body_ids(const meko::World& world)
{
    std::vector<meko::BodyId> ids;
    for (const meko::Body& body : world.bodies()) ids.push_back(body.id);
    return ids;
}

// Steps the world by a frame with the scene bodies' torques applied. Forces stay until a call takes a
// step, so they are applied again only once one has.
class Driver {
public:
    void update(const meko::Scene& scene, meko::World& world, double elapsed)
    {
        push(scene, world);
        if (world.update(elapsed) > 0) mPending = false;
    }
    void step(const meko::Scene& scene, meko::World& world)
    {
        push(scene, world);
        world.step();
        mPending = false;
    }
    void reset(const meko::World& world)
    {
        mIds = body_ids(world);
        mPending = false;
    }

private:
    void push(const meko::Scene& scene, meko::World& world)
    {
        if (!mPending) meko::apply_scene_torques(world, scene, mIds);
        meko::apply_scene_motions(world, scene);
        mPending = true;
    }
    std::vector<meko::BodyId> mIds;
    bool mPending = false;
};

int run(const Options& options)
{
    const meko::Scene scene = meko::read_scene(options.scene);
    meko::World world = meko::load_world(scene);
    Driver driver;
    driver.reset(world);
    meko::RenderGeometryBuilder geometry;
    geometry.add_world(world);
    // The pictures of the textured bodies, each from its asset's folder.
    const std::vector<meko::raster::Image> pictures =
        options.sprites
            ? meko::raster::read_textures(geometry.geometry().textures,
                                          meko::raster::texture_folders(scene, world, geometry.geometry()))
            : std::vector<meko::raster::Image>{};

    if (!glfwInit()) throw std::runtime_error("GLFW cannot initialise (no display?)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, 4);
    GLFWwindow* window = glfwCreateWindow(options.width, options.height, "meko viewer", nullptr, nullptr);
    if (!window) {
        glfwTerminate();
        throw std::runtime_error("cannot create an OpenGL 3.3 core window");
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(options.frames > 0 ? 0 : 1);
    viewer::Gl gl{};
    if (!viewer::load_gl(gl, glfwGetProcAddress)) throw std::runtime_error("OpenGL 3.3 functions missing");
    Controls controls;
    controls.sprites = options.sprites;
    glfwSetWindowUserPointer(window, &controls);
    glfwSetKeyCallback(window, on_key);

    Programs programs;
    programs.flat = compile_program(gl, vertex_shader, fragment_shader);
    programs.sprite = compile_program(gl, sprite_vertex_shader, sprite_fragment_shader);
    programs.color = gl.GetUniformLocation(programs.flat, "color");
    programs.flat_transform = gl.GetUniformLocation(programs.flat, "transform");
    programs.sprite_transform = gl.GetUniformLocation(programs.sprite, "transform");
    programs.picture = gl.GetUniformLocation(programs.sprite, "picture");
    gl.UseProgram(programs.flat);
    gl.Enable(GL_BLEND);
    gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    GpuScene gpu = upload(gl, geometry.geometry(), scene, world, pictures);
    const auto bounds = scene_bounds(scene, geometry.geometry());

    double last_time = glfwGetTime();
    for (int frame = 1; !glfwWindowShouldClose(window); ++frame) {
        if (controls.reset) {
            // A reset reloads the scene; the topology is the same, only positions change.
            world = meko::load_world(scene);
            driver.reset(world);
            controls.reset = false;
        }
        const double now = glfwGetTime();
        // Headless runs use a fixed frame time so that screenshots do not depend on machine speed.
        const double elapsed = options.frames > 0 ? frame_seconds : now - last_time;
        last_time = now;
        if (!controls.paused) driver.update(scene, world, elapsed);
        if (controls.paused && controls.step) driver.step(scene, world);
        controls.step = false;
        geometry.update(world);

        int width = 0, height = 0;
        glfwGetFramebufferSize(window, &width, &height);
        gl.Viewport(0, 0, width, height);
        gl.UseProgram(programs.sprite);
        set_camera(gl, programs.sprite_transform, bounds, width, height);
        gl.UseProgram(programs.flat);
        set_camera(gl, programs.flat_transform, bounds, width, height);
        update_positions(gl, gpu, geometry.geometry());
        update_obstacles(gl, gpu, world, scene);
        draw(gl, gpu, geometry.geometry(), programs, controls.sprites);
        if (options.frames > 0 && frame >= options.frames) {
            if (!options.screenshot.empty()) write_screenshot(gl, width, height, options.screenshot);
            break;
        }
        glfwSwapBuffers(window);
        glfwPollEvents();
    }
    glfwDestroyWindow(window);
    glfwTerminate();
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    try {
        return run(parse_options(argc, argv));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "meko-viewer: %s\n", e.what());
        return 1;
    }
}
