// meko-viewer: the minimal OpenGL 3.3 program that runs a meko scene and draws it from the runtime's
// render geometry (fill triangles, springs by kind, drawn outline). Copy it into your game.
//
//   meko-viewer SCENE.scene.json [--size WxH] [--frames N --screenshot OUT.png]
//   keys: space = pause / resume, S = one step while paused, R = reset, Esc = quit
// GLFW must not include the legacy <GL/gl.h>: gl.hpp brings the core profile header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "gl.hpp"
#include "meko/palette/spring_palette.hpp"
#include "meko/raster/camera.hpp"
#include "meko/raster/png.hpp"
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

struct Options {
    std::string scene;
    int width = 960;
    int height = 600;
    int frames = 0; // 0: run until the window closes
    std::string screenshot;
};

Options parse_options(int argc, char** argv)
{
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        const bool has_value = i + 1 < argc;
        if (arg == "--frames" && has_value) {
            o.frames = std::atoi(argv[++i]);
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
        throw std::runtime_error(
            "usage: meko-viewer SCENE.scene.json [--size WxH] [--frames N --screenshot OUT.png]");
    if (!o.screenshot.empty() && o.frames <= 0)
        throw std::runtime_error("--screenshot needs --frames N (N > 0)");
    return o;
}

GLuint compile_program(const viewer::Gl& gl)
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
    gl.AttachShader(program, compile(GL_VERTEX_SHADER, vertex_shader));
    gl.AttachShader(program, compile(GL_FRAGMENT_SHADER, fragment_shader));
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

// Everything on the GPU for one loaded world: the topology is uploaded once, positions every frame.
struct GpuScene {
    VertexStream particles, outline, obstacles;
    GLuint fill = 0;
    GLuint springs[meko::spring_kind_count] = {};
    std::vector<GLint> obstacle_first;
    std::vector<GLsizei> obstacle_count;
};

GpuScene upload(const viewer::Gl& gl, const meko::RenderGeometry& g, const meko::Scene& scene)
{
    GpuScene s;
    s.particles = make_stream(gl, g.particles, GL_DYNAMIC_DRAW);
    s.fill = make_indices(gl, g.fill_indices);
    for (int kind = 0; kind < meko::spring_kind_count; ++kind)
        s.springs[kind] = make_indices(gl, g.spring_indices[kind]);
    s.outline = make_stream(gl, g.outline, GL_DYNAMIC_DRAW);
    std::vector<meko::Vec2> segments;
    for (const auto& polyline : scene.obstacles) {
        s.obstacle_first.push_back(static_cast<GLint>(segments.size()));
        s.obstacle_count.push_back(static_cast<GLsizei>(polyline.size()));
        segments.insert(segments.end(), polyline.begin(), polyline.end());
    }
    s.obstacles = make_stream(gl, segments, GL_STATIC_DRAW);
    return s;
}

void update_positions(const viewer::Gl& gl, const GpuScene& s, const meko::RenderGeometry& g)
{
    gl.BindBuffer(GL_ARRAY_BUFFER, s.particles.vbo);
    gl.BufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(g.particles.size() * sizeof(meko::Vec2)),
                     g.particles.data());
    gl.BindBuffer(GL_ARRAY_BUFFER, s.outline.vbo);
    gl.BufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(g.outline.size() * sizeof(meko::Vec2)),
                     g.outline.data());
}

void draw(const viewer::Gl& gl, const GpuScene& s, const meko::RenderGeometry& g, GLint color)
{
    gl.ClearColor(0.96f, 0.955f, 0.93f, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.Uniform4f(color, 0.27f, 0.27f, 0.3f, 1.0f);
    gl.BindVertexArray(s.obstacles.vao);
    for (std::size_t k = 0; k < s.obstacle_first.size(); ++k)
        gl.DrawArrays(GL_LINE_STRIP, s.obstacle_first[k], s.obstacle_count[k]);

    // Fill triangles and springs index the particle buffer; one draw call each for all bodies.
    gl.BindVertexArray(s.particles.vao);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, s.fill);
    // Colours from meko::palette, the table the editor and `meko bake --preview` draw with.
    const auto set_colour = [&](meko::palette::Colour c) {
        gl.Uniform4f(color, c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, c.a / 255.0f);
    };
    set_colour(meko::palette::triangle_fill);
    gl.DrawElements(GL_TRIANGLES, static_cast<GLsizei>(g.fill_indices.size()), GL_UNSIGNED_INT, nullptr);
    for (int kind = meko::spring_kind_count - 1; kind >= 0; --kind) {
        gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, s.springs[kind]);
        set_colour(meko::palette::spring_colour(static_cast<meko::SpringKind>(kind)));
        gl.DrawElements(GL_LINES, static_cast<GLsizei>(g.spring_indices[kind].size()), GL_UNSIGNED_INT,
                        nullptr);
    }

    // The drawn outline (bent springs when a body keeps its perimeter or area): one loop per body.
    gl.BindVertexArray(s.outline.vao);
    gl.Uniform4f(color, 0.1f, 0.24f, 0.43f, 1.0f);
    for (const meko::BodyRenderRange& body : g.bodies)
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
};

void on_key(GLFWwindow* window, int key, int, int action, int)
{
    if (action != GLFW_PRESS) return;
    auto* controls = static_cast<Controls*>(glfwGetWindowUserPointer(window));
    if (key == GLFW_KEY_SPACE) controls->paused = !controls->paused;
    if (key == GLFW_KEY_S) controls->step = true;
    if (key == GLFW_KEY_R) controls->reset = true;
    if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(window, GLFW_TRUE);
}

int run(const Options& options)
{
    const meko::Scene scene = meko::read_scene(options.scene);
    meko::World world = meko::load_world(scene);
    meko::RenderGeometryBuilder geometry;
    geometry.add_world(world);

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
    glfwSetWindowUserPointer(window, &controls);
    glfwSetKeyCallback(window, on_key);

    const GLuint program = compile_program(gl);
    gl.UseProgram(program);
    const GLint color = gl.GetUniformLocation(program, "color");
    const GLint transform = gl.GetUniformLocation(program, "transform");
    gl.Enable(GL_BLEND);
    gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    GpuScene gpu = upload(gl, geometry.geometry(), scene);
    const auto bounds = scene_bounds(scene, geometry.geometry());

    double last_time = glfwGetTime();
    for (int frame = 1; !glfwWindowShouldClose(window); ++frame) {
        if (controls.reset) {
            // A reset reloads the scene; the topology is the same, only positions change.
            world = meko::load_world(scene);
            controls.reset = false;
        }
        const double now = glfwGetTime();
        // Headless runs use a fixed frame time so that screenshots do not depend on machine speed.
        const double elapsed = options.frames > 0 ? frame_seconds : now - last_time;
        last_time = now;
        if (!controls.paused) world.update(elapsed);
        if (controls.paused && controls.step) world.step();
        controls.step = false;
        geometry.update(world);

        int width = 0, height = 0;
        glfwGetFramebufferSize(window, &width, &height);
        gl.Viewport(0, 0, width, height);
        set_camera(gl, transform, bounds, width, height);
        update_positions(gl, gpu, geometry.geometry());
        draw(gl, gpu, geometry.geometry(), color);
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
