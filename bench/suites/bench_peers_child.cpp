#include "bench_peers_child.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "meko/asset.hpp"
#include "meko/error.hpp"
#include "meko/internal/file_io.hpp"

namespace meko::bench {

namespace {

constexpr std::string_view problem_magic = "meko-drop-problem";
constexpr std::string_view run_magic = "meko-drop-run";
constexpr std::size_t format_version = 1;
// Counts above this are a corrupt file, not a problem (10,000 bodies of 400 particles is 4 M points).
constexpr std::size_t max_count = std::size_t{1} << 24;

// --- writing ---

std::string number(double value)
{
    if (std::isnan(value)) return "nan";
    char text[64];
    const auto end = std::to_chars(text, text + sizeof text, value).ptr;
    return {text, end};
}

class FileWriter {
public:
    void line(std::string_view keyword, const std::string& values)
    {
        mText.append(keyword).append(" ").append(values).append("\n");
    }
    void line(std::string_view keyword, std::size_t count) { line(keyword, std::to_string(count)); }
    void line(std::string_view keyword, double value) { line(keyword, number(value)); }
    void point(Vec2 p) { mText.append(number(p.x)).append(" ").append(number(p.y)).append("\n"); }
    void points(std::string_view keyword, const std::vector<Vec2>& points)
    {
        line(keyword, points.size());
        for (const Vec2 p : points) point(p);
    }
    std::string& text() { return mText; }

private:
    std::string mText;
};

// --- reading ---

// Reads a file line by line, each line's words checked against what the format says comes next.
class FileReader {
public:
    explicit FileReader(const std::filesystem::path& path)
        : mSource(path.string()), mBytes(read_file_bytes(path))
    {
    }

    // The next line's words after `keyword`, exactly `count` of them; `expected` names them in errors.
    std::vector<std::string_view> words(std::string_view keyword, std::size_t count,
                                        std::string_view expected)
    {
        const std::string_view text = next_line();
        std::vector<std::string_view> found = split(text);
        const bool keyed = keyword.empty() || (!found.empty() && found.front() == keyword);
        if (keyed && !keyword.empty()) found.erase(found.begin());
        if (!keyed || found.size() != count) fail(expected, text);
        return found;
    }
    double value(std::string_view keyword)
    {
        const auto w = words(keyword, 1, std::string(keyword) + " NUMBER");
        return to_double(w[0], keyword);
    }
    std::size_t count(std::string_view keyword, std::size_t most = max_count, std::string_view name = "COUNT")
    {
        const auto w = words(keyword, 1, std::string(keyword) + " " + std::string(name));
        return to_count(w[0], most, keyword);
    }
    Vec2 point(std::string_view keyword = {})
    {
        const auto w = words(keyword, 2, keyword.empty() ? "X Y" : std::string(keyword) + " X Y");
        return {to_double(w[0], "X"), to_double(w[1], "Y")};
    }
    std::vector<Vec2> points(std::string_view keyword)
    {
        std::vector<Vec2> list(count(keyword));
        for (Vec2& p : list) p = point();
        return list;
    }
    // The next `size` raw bytes, which must end the file.
    std::span<const std::byte> tail(std::size_t size)
    {
        if (mBytes.size() - mOffset != size)
            error("the last " + std::to_string(size) + " bytes", "a file of another length");
        return std::span(mBytes).subspan(mOffset);
    }
    // Nothing but blank space may follow.
    void end()
    {
        while (mOffset < mBytes.size()) {
            const std::string_view text = next_line();
            if (!split(text).empty()) fail("the end of the file", text);
        }
    }
    const std::string& source() const { return mSource; }

private:
    std::string_view next_line()
    {
        ++mLine;
        if (mOffset >= mBytes.size()) return {};
        const auto* start = reinterpret_cast<const char*>(mBytes.data()) + mOffset;
        const std::string_view rest(start, mBytes.size() - mOffset);
        const std::size_t length = std::min(rest.find('\n'), rest.size());
        mOffset += std::min(length + 1, rest.size());
        return rest.substr(0, length);
    }
    static std::vector<std::string_view> split(std::string_view text)
    {
        std::vector<std::string_view> words;
        std::size_t at = 0;
        while (at < text.size()) {
            const std::size_t start = text.find_first_not_of(" \t\r", at);
            if (start == std::string_view::npos) break;
            const std::size_t stop = std::min(text.find_first_of(" \t\r", start), text.size());
            words.push_back(text.substr(start, stop - start));
            at = stop;
        }
        return words;
    }
    double to_double(std::string_view word, std::string_view what) const
    {
        double v = 0.0;
        const auto [last, status] = std::from_chars(word.data(), word.data() + word.size(), v);
        if (status != std::errc{} || last != word.data() + word.size())
            error(std::string(what) + " as a number", word);
        return v;
    }
    std::size_t to_count(std::string_view word, std::size_t most, std::string_view what) const
    {
        std::size_t v = 0;
        const auto [last, status] = std::from_chars(word.data(), word.data() + word.size(), v);
        if (status != std::errc{} || last != word.data() + word.size() || v > most)
            error(std::string(what) + " as a count up to " + std::to_string(most), word);
        return v;
    }
    [[noreturn]] void fail(std::string_view expected, std::string_view found) const
    {
        // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "'" + std::string&&.
        const auto quoted = [](std::string_view text) { return std::string("'").append(text).append("'"); };
        error(quoted(expected), found.empty() ? "nothing" : quoted(found));
    }
    [[noreturn]] void error(const std::string& expected, std::string_view found) const
    {
        constexpr std::size_t shown = 60; // a binary or overlong line is cut short
        std::string text(found.substr(0, shown));
        if (found.size() > shown) text += "...";
        throw Error(mSource, "line " + std::to_string(mLine), "expected " + expected + ", found " + text);
    }

    std::string mSource;
    std::vector<std::byte> mBytes;
    std::size_t mOffset = 0;
    std::size_t mLine = 0;
};

void read_header(FileReader& in, std::string_view magic)
{
    const std::size_t version = in.count(magic, max_count, "VERSION");
    if (version != format_version) {
        throw Error(in.source(), "line 1",
                    "format version " + std::to_string(version) + ", this program reads version " +
                        std::to_string(format_version));
    }
}

// Checks what the engines rely on and the format cannot say; throws naming the file.
void check_problem(const DropProblem& problem, const std::string& source)
{
    const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
    if (!positive(problem.step_dt)) throw Error(source, "step_dt", "must be a positive number");
    if (problem.steps < 1) throw Error(source, "steps", "must be at least 1");
    if (!positive(problem.particle_radius))
        throw Error(source, "particle_radius", "must be a positive number");
    if (problem.terrain.size() < 2) throw Error(source, "terrain", "needs at least two points");
}

} // namespace

void write_drop_problem(const std::filesystem::path& path, const DropProblem& problem)
{
    FileWriter out;
    out.line(problem_magic, format_version);
    out.line("gravity", number(problem.gravity.x) + " " + number(problem.gravity.y));
    out.line("step_dt", problem.step_dt);
    out.line("steps", static_cast<std::size_t>(problem.steps));
    out.line("friction", problem.friction);
    out.line("restitution", problem.restitution);
    out.line("particle_radius", problem.particle_radius);
    out.line("body_contact", problem.body_contact ? std::size_t{1} : std::size_t{0});
    out.points("body_origins", problem.body_origins);
    out.points("terrain", problem.terrain);
    out.line("obstacles", problem.obstacles.size());
    for (const auto& polyline : problem.obstacles) out.points("polyline", polyline);
    const std::vector<std::byte> body = encode_asset_binary(problem.body);
    out.line("body", body.size());
    std::string& text = out.text();
    text.append(reinterpret_cast<const char*>(body.data()), body.size());
    write_file_atomically(path, text);
}

DropProblem read_drop_problem(const std::filesystem::path& path)
{
    FileReader in(path);
    read_header(in, problem_magic);
    DropProblem problem;
    problem.gravity = in.point("gravity");
    problem.step_dt = in.value("step_dt");
    problem.steps = static_cast<int>(in.count("steps", std::numeric_limits<int>::max()));
    problem.friction = in.value("friction");
    problem.restitution = in.value("restitution");
    problem.particle_radius = in.value("particle_radius");
    problem.body_contact = in.count("body_contact", 1) == 1;
    problem.body_origins = in.points("body_origins");
    problem.terrain = in.points("terrain");
    problem.obstacles.resize(in.count("obstacles"));
    for (auto& polyline : problem.obstacles) polyline = in.points("polyline");
    const std::size_t body_bytes = in.count("body", std::numeric_limits<std::uint32_t>::max());
    problem.body = decode_asset_binary(in.tail(body_bytes), in.source() + " (body)");
    check_problem(problem, in.source());
    return problem;
}

void write_drop_run(const std::filesystem::path& path, const DropRun& run)
{
    FileWriter out;
    out.line(run_magic, format_version);
    out.line("wall_seconds", run.wall_seconds);
    out.points("positions", run.positions);
    out.line("body_contacts", run.body_contacts);
    out.line("obstacle_contacts", run.obstacle_contacts);
    write_file_atomically(path, out.text());
}

DropRun read_drop_run(const std::filesystem::path& path)
{
    FileReader in(path);
    read_header(in, run_magic);
    DropRun run;
    run.wall_seconds = in.value("wall_seconds");
    run.positions = in.points("positions");
    run.body_contacts = in.count("body_contacts");
    run.obstacle_contacts = in.count("obstacle_contacts");
    in.end();
    return run;
}

} // namespace meko::bench
