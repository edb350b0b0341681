#include "report.hpp"

#include <nlohmann/json.hpp>

#include <sstream>

#include "meko/asset.hpp"
#include "meko/error.hpp"
#include "meko/internal/file_io.hpp"
#include "metric_rows.hpp"

namespace meko::cli {
namespace {

std::string joined_outputs(const BakeResult& r)
{
    std::string out;
    for (const std::string& o : r.outputs) out += (out.empty() ? "" : ";") + o;
    return out;
}

// The metrics exactly, one member per row of the QualityMetrics field table.
nlohmann::json metrics_json(const QualityMetrics& m)
{
    nlohmann::json out = nlohmann::json::object();
    for (const MetricRow& row : metric_rows()) out[row.name] = nlohmann::json::parse(row.exact(m));
    return out;
}

std::uint64_t particle_count(const QualityMetrics& m)
{
    return std::uint64_t{m.hull_particles} + m.added_particles;
}

std::string sag_cell(const meshgen::Sag& sag)
{
    return sag.rests ? nlohmann::json(sag.fraction).dump() : "collapses";
}

std::string json_report(const std::vector<BakeResult>& results)
{
    nlohmann::json list = nlohmann::json::array();
    for (const BakeResult& r : results) {
        list.push_back({{"input", r.input},
                        {"algorithm", r.algorithm},
                        {"ok", r.ok},
                        {"error", r.ok ? nlohmann::json(nullptr) : nlohmann::json(r.error)},
                        {"output", r.ok ? nlohmann::json(r.outputs) : nlohmann::json::array()},
                        {"particles", r.ok ? nlohmann::json(particle_count(r.metrics)) : nlohmann::json()},
                        {"metrics", r.ok ? metrics_json(r.metrics) : nlohmann::json()},
                        {"sag", r.ok ? sag_json(r.sag) : nlohmann::json()}});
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

std::vector<std::string> csv_columns()
{
    std::vector<std::string> columns = {"input", "algorithm", "ok", "error", "output", "particles"};
    for (const MetricRow& row : metric_rows()) columns.push_back(row.name);
    columns.push_back("sag");
    return columns;
}

std::vector<std::string> csv_cells(const BakeResult& r)
{
    std::vector<std::string> cells = {
        r.input, r.algorithm,       r.ok ? "true" : "false",
        r.error, joined_outputs(r), r.ok ? std::to_string(particle_count(r.metrics)) : ""};
    for (const MetricRow& row : metric_rows()) cells.push_back(r.ok ? row.exact(r.metrics) : "");
    cells.push_back(r.ok ? sag_cell(r.sag) : "");
    return cells;
}

std::string csv_report(const std::vector<BakeResult>& results)
{
    std::ostringstream out;
    auto line = [&](const std::vector<std::string>& row) {
        for (std::size_t c = 0; c < row.size(); ++c) out << (c ? "," : "") << csv_cell(row[c]);
        out << '\n';
    };
    line(csv_columns());
    for (const BakeResult& r : results) line(csv_cells(r));
    return out.str();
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
    out << "| input | algorithm | ok | particles |";
    for (const MetricRow& row : metric_rows()) out << " " << row.label << " |";
    out << " sag at rest | error |\n| --- | --- | --- | ---: |";
    for (std::size_t k = 0; k <= metric_rows().size(); ++k) out << " ---: |";
    out << " --- |\n";
    for (const BakeResult& r : results) {
        out << "| " << markdown_cell(r.input) << " | " << r.algorithm << " | " << (r.ok ? "yes" : "no")
            << " | " << (r.ok ? std::to_string(particle_count(r.metrics)) : "") << " |";
        for (const MetricRow& row : metric_rows()) out << " " << (r.ok ? row.value(r.metrics) : "") << " |";
        out << " " << (r.ok ? meshgen::sag_text(r.sag) : "") << " | " << (r.ok ? "" : markdown_cell(r.error))
            << " |\n";
    }
    return out.str();
}

} // namespace

nlohmann::json sag_json(const meshgen::Sag& sag)
{
    return {{"fraction", sag.rests ? nlohmann::json(sag.fraction) : nlohmann::json()}, {"rests", sag.rests}};
}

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
