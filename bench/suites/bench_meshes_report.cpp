#include "bench_meshes_report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "bench_report.hpp"
#include "meko/error.hpp"

namespace meko::bench {
namespace {

void write_atomically(const std::filesystem::path& path, const std::string& text)
{
    const std::filesystem::path tmp = path.string() + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        if (!out) throw Error(tmp.string(), "", "cannot be written");
    }
    std::filesystem::rename(tmp, path);
}

std::string cell(const nlohmann::json& value, double scale = 1.0, int digits = 3)
{
    return value.is_number() ? format_number(scale * value.get<double>(), digits) : "-";
}

// The measured stable step of the cdt mesh of each hull: the plot's reference.
std::map<std::string, double> cdt_steps(const nlohmann::json& records)
{
    std::map<std::string, double> steps;
    for (const auto& r : records)
        if (r["algorithm"] == "cdt" && r["measured_stable_dt"].is_number())
            steps[r["hull"].get<std::string>()] = r["measured_stable_dt"].get<double>();
    return steps;
}

struct Point {
    double x = 0.0;
    double y = 0.0;
};

// A log-y scatter panel at (left, top), size w x h, in SVG user units.
class Panel {
public:
    Panel(double left, double top, double w, double h, double y_lo, double y_hi)
        : mLeft(left), mTop(top), mW(w), mH(h), mYLo(std::log10(y_lo)), mYHi(std::log10(y_hi))
    {
    }

    double px(double angle) const { return mLeft + mW * std::clamp(angle / 60.0, 0.0, 1.0); }
    double py(double value) const
    {
        const double t = (std::log10(std::max(value, 1e-300)) - mYLo) / (mYHi - mYLo);
        return mTop + mH * (1.0 - std::clamp(t, 0.0, 1.0));
    }

    void frame(std::ostringstream& svg, const std::string& title, const std::string& y_label) const
    {
        svg << "<rect x='" << mLeft << "' y='" << mTop << "' width='" << mW << "' height='" << mH
            << "' fill='none' stroke='#444'/>\n";
        svg << "<text x='" << mLeft + mW / 2 << "' y='" << mTop - 8 << "' text-anchor='middle'>" << title
            << "</text>\n";
        for (int a = 0; a <= 60; a += 10) {
            svg << "<line x1='" << px(a) << "' y1='" << mTop << "' x2='" << px(a) << "' y2='" << mTop + mH
                << "' stroke='#ddd'/>\n";
            svg << "<text x='" << px(a) << "' y='" << mTop + mH + 14 << "' text-anchor='middle'>" << a
                << "</text>\n";
        }
        for (int e = static_cast<int>(std::ceil(mYLo)); e <= static_cast<int>(std::floor(mYHi)); ++e) {
            const double y = py(std::pow(10.0, e));
            svg << "<line x1='" << mLeft << "' y1='" << y << "' x2='" << mLeft + mW << "' y2='" << y
                << "' stroke='#ddd'/>\n";
            svg << "<text x='" << mLeft - 4 << "' y='" << y + 4 << "' text-anchor='end'>1e" << e
                << "</text>\n";
        }
        svg << "<text x='" << mLeft + mW / 2 << "' y='" << mTop + mH + 30
            << "' text-anchor='middle'>min triangle angle (deg)</text>\n";
        svg << "<text transform='translate(" << mLeft - 42 << "," << mTop + mH / 2
            << ") rotate(-90)' text-anchor='middle'>" << y_label << "</text>\n";
    }

private:
    double mLeft, mTop, mW, mH, mYLo, mYHi;
};

const std::vector<std::string>& palette()
{
    static const std::vector<std::string> colours{"#d62728", "#ff7f0e", "#1f77b4", "#2ca02c", "#9467bd",
                                                  "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
    return colours;
}

} // namespace

void write_mesh_quality_table(const std::filesystem::path& path, const nlohmann::json& records)
{
    std::ostringstream md;
    md << "| hull | mesh | particles | floppy modes | min angle (deg) | worst radius-edge | predicted dt "
          "(ms) "
          "| measured dt (ms) | measured / predicted | drop area error (%) | drop max strain (%) | inverted "
          "triangles |\n";
    md << "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
    for (const auto& r : records) {
        const nlohmann::json& measured = r["measured_stable_dt"];
        const std::string ratio =
            measured.is_number() ? format_number(measured.get<double>() / r["stable_dt"].get<double>()) : "-";
        md << "| " << r["hull"].get<std::string>() << " | " << r["algorithm"].get<std::string>() << " | "
           << r["particles"].get<std::size_t>() << " | " << r["floppy_modes"].get<int>() << " | "
           << cell(r["min_angle_deg"]) << " | " << cell(r["worst_radius_edge"]) << " | "
           << cell(r["stable_dt"], 1e3) << " | " << cell(measured, 1e3) << " | " << ratio << " | "
           << cell(r["area_error"], 100.0) << " | " << cell(r["max_strain"], 100.0) << " | "
           << r["inverted_triangles"].get<std::size_t>() << (r["blew_up"].get<bool>() ? " (blew up)" : "")
           << " |\n";
    }
    write_atomically(path, md.str());
}

void write_mesh_quality_plot(const std::filesystem::path& path, const nlohmann::json& records)
{
    std::vector<std::string> meshes;
    for (const auto& r : records) {
        const std::string name = r["algorithm"].get<std::string>();
        if (std::find(meshes.begin(), meshes.end(), name) == meshes.end()) meshes.push_back(name);
    }
    const auto reference = cdt_steps(records);
    std::ostringstream svg;
    svg << "<svg xmlns='http://www.w3.org/2000/svg' width='980' height='440' font-family='sans-serif' "
           "font-size='11'>\n<rect width='980' height='440' fill='white'/>\n";
    const Panel step(70, 40, 340, 320, 0.1, 10.0);
    const Panel strain(500, 40, 340, 320, 1e-4, 10.0);
    step.frame(svg, "stable step (measured, damped), relative to cdt", "stable step / cdt's");
    strain.frame(svg, "drop test: largest spring strain", "max |L - L0| / L0");
    for (std::size_t k = 0; k < meshes.size(); ++k) {
        const std::string& colour = palette()[k % palette().size()];
        for (const auto& r : records) {
            if (r["algorithm"] != meshes[k]) continue;
            const double angle = r["min_angle_deg"].get<double>();
            const auto ref = reference.find(r["hull"].get<std::string>());
            if (r["measured_stable_dt"].is_number() && ref != reference.end())
                svg << "<circle cx='" << step.px(angle) << "' cy='"
                    << step.py(r["measured_stable_dt"].get<double>() / ref->second) << "' r='3.5' fill='"
                    << colour << "' fill-opacity='0.8'/>\n";
            svg << "<circle cx='" << strain.px(angle) << "' cy='" << strain.py(r["max_strain"].get<double>())
                << "' r='3.5' fill='" << colour << "' fill-opacity='0.8'/>\n";
        }
        const double y = 50.0 + 16.0 * static_cast<double>(k);
        svg << "<circle cx='866' cy='" << y - 4 << "' r='4' fill='" << colour << "'/><text x='876' y='" << y
            << "'>" << meshes[k] << "</text>\n";
    }
    svg << "<text x='70' y='430' fill='gray' font-size='9'>meko bench --only meshes: every sample hull, one "
           "point per hull and mesh (1 m bodies)</text>\n</svg>\n";
    write_atomically(path, svg.str());
}

} // namespace meko::bench
