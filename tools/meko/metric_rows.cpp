#include "metric_rows.hpp"

#include "table.hpp"

namespace meko::cli {
namespace {

MetricRow count(std::string label, std::uint32_t QualityMetrics::*field)
{
    return {std::move(label), [field](const QualityMetrics& m) { return std::to_string(m.*field); }};
}

MetricRow number(std::string label, double QualityMetrics::*field, int digits = 4)
{
    return {std::move(label),
            [field, digits](const QualityMetrics& m) { return format_number(m.*field, digits); }};
}

} // namespace

const std::vector<MetricRow>& metric_rows()
{
    static const std::vector<MetricRow> rows = {
        count("hull particles", &QualityMetrics::hull_particles),
        count("added particles", &QualityMetrics::added_particles),
        count("hull springs", &QualityMetrics::hull_springs),
        count("internal springs", &QualityMetrics::internal_springs),
        count("external springs", &QualityMetrics::external_springs),
        count("triangles", &QualityMetrics::triangles),
        number("min spring angle (deg)", &QualityMetrics::min_spring_angle_deg),
        number("max spring angle (deg)", &QualityMetrics::max_spring_angle_deg),
        number("min triangle angle (deg)", &QualityMetrics::min_triangle_angle_deg),
        number("max triangle angle (deg)", &QualityMetrics::max_triangle_angle_deg),
        number("p5 min angle (deg)", &QualityMetrics::p5_min_angle_deg),
        number("worst radius-edge", &QualityMetrics::worst_radius_edge),
        {"floppy modes", [](const QualityMetrics& m) { return std::to_string(m.floppy_modes); }},
        number("stable dt (s)", &QualityMetrics::stable_dt),
        {"build (ms)",
         [](const QualityMetrics& m) {
             return m.build_ms > 0.0 ? format_number(m.build_ms, 3) : "not recorded";
         }},
    };
    return rows;
}

} // namespace meko::cli
