#include "report.hpp"

#include <nlohmann/json.hpp>

#include <iomanip>
#include <sstream>

#include "meko/asset.hpp"
#include "meko/error.hpp"
#include "meko/internal/file_io.hpp"

namespace meko::cli {
namespace {

std::string joined_outputs(const BakeResult& r)
{
    std::string out;
    for (const std::string& o : r.outputs) out += (out.empty() ? "" : ";") + o;
    return out;
}

std::string json_report(const std::vector<BakeResult>& results)
{
    nlohmann::json list = nlohmann::json::array();
    for (const BakeResult& r : results) {
        const QualityMetrics& m = r.metrics;
        list.push_back(
            {{"input", r.input},
             {"algorithm", r.algorithm},
             {"ok", r.ok},
             {"error", r.ok ? nlohmann::json(nullptr) : nlohmann::json(r.error)},
             {"output", r.ok ? nlohmann::json(r.outputs) : nlohmann::json::array()},
             {"particles", m.hull_particles + m.added_particles},
             {"springs",
              {{"hull", m.hull_springs}, {"internal", m.internal_springs}, {"external", m.external_springs}}},
             {"triangles", m.triangles},
             {"min_angle_deg", m.min_spring_angle_deg},
             {"max_angle_deg", m.max_spring_angle_deg},
             {"floppy_modes", m.floppy_modes},
             {"stable_dt", m.stable_dt},
             {"build_ms", m.build_ms}});
    }
    return nlohmann::json{{"results", list}}.dump(2) + "\n";
}

// RFC 4180 quoting.
std::string csv_cell(const std::string& text)
{
    if (text.find_first_of(",\"\n") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

std::vector<std::string> cells(const BakeResult& r)
{
    const QualityMetrics& m = r.metrics;
    auto num = [&](double v) { return r.ok ? nlohmann::json(v).dump() : std::string(); };
    auto count = [&](std::uint32_t v) { return r.ok ? std::to_string(v) : std::string(); };
    return {r.input,
            r.algorithm,
            r.ok ? "true" : "false",
            r.error,
            joined_outputs(r),
            count(m.hull_particles + m.added_particles),
            count(m.hull_springs),
            count(m.internal_springs),
            count(m.external_springs),
            count(m.triangles),
            num(m.min_spring_angle_deg),
            num(m.max_spring_angle_deg),
            r.ok ? std::to_string(m.floppy_modes) : std::string(),
            num(m.stable_dt),
            num(m.build_ms)};
}

const std::vector<std::string> columns = {"input",        "algorithm",        "ok",
                                          "error",        "output",           "particles",
                                          "springs_hull", "springs_internal", "springs_external",
                                          "triangles",    "min_angle_deg",    "max_angle_deg",
                                          "floppy_modes", "stable_dt",        "build_ms"};

std::string csv_report(const std::vector<BakeResult>& results)
{
    std::ostringstream out;
    auto line = [&](const std::vector<std::string>& row) {
        for (std::size_t c = 0; c < row.size(); ++c) out << (c ? "," : "") << csv_cell(row[c]);
        out << '\n';
    };
    line(columns);
    for (const BakeResult& r : results) line(cells(r));
    return out.str();
}

std::string rounded(double value)
{
    std::ostringstream s;
    s << std::setprecision(4) << value;
    return s.str();
}

std::string markdown_cell(const std::string& text)
{
    std::string escaped;
    for (char c : text) escaped += c == '|' ? std::string("\\|") : std::string(1, c);
    return escaped;
}

// The Markdown form is for reading: output paths are left out and numbers are rounded.
std::string markdown_report(const std::vector<BakeResult>& results)
{
    std::ostringstream out;
    out << "| input | algorithm | ok | particles | springs (hull/internal/external) | triangles | min angle "
           "(deg) | "
           "max angle (deg) | floppy modes | stable dt (s) | build (ms) | error |\n";
    out << "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n";
    for (const BakeResult& r : results) {
        const QualityMetrics& m = r.metrics;
        out << "| " << markdown_cell(r.input) << " | " << r.algorithm << " | " << (r.ok ? "yes" : "no")
            << " | ";
        if (r.ok) {
            out << m.hull_particles + m.added_particles << " | " << m.hull_springs << "/"
                << m.internal_springs << "/" << m.external_springs << " | " << m.triangles << " | "
                << rounded(m.min_spring_angle_deg) << " | " << rounded(m.max_spring_angle_deg) << " | "
                << m.floppy_modes << " | " << rounded(m.stable_dt) << " | " << rounded(m.build_ms)
                << " | |\n";
        } else {
            out << " | | | | | | | | " << markdown_cell(r.error) << " |\n";
        }
    }
    return out.str();
}

} // namespace

bool is_report_path(const std::filesystem::path& path)
{
    const std::string ext = path.extension().string();
    return ext == ".json" || ext == ".csv" || ext == ".md";
}

void write_report(const std::filesystem::path& path, const std::vector<BakeResult>& results)
{
    const std::string ext = path.extension().string();
    if (ext == ".json")
        write_file_atomically(path, json_report(results));
    else if (ext == ".csv")
        write_file_atomically(path, csv_report(results));
    else if (ext == ".md")
        write_file_atomically(path, markdown_report(results));
    else
        throw Error(path.string(), "--report", "extension must be .json, .csv or .md");
}

} // namespace meko::cli
