#pragma once

// The field tables of the asset's small records: QualityMetrics and BodyModel, one row per field, in
// file order. Every place that lists their fields reads these tables instead: the binary codec
// (record layout and the version that added each field), the JSON codec (key names), validation
// (ranges), `meko inspect` and `meko compare`, the bake reports and the editor's metric rows.
//
// To add a field: declare the member in runtime/include/meko/asset.hpp and add its row at the end
// of its table here (the build fails while a member has no row). A field in the binary record is a
// format change: give it `since_minor` = the next minor version, raise asset_minor_version, and
// document it in docs/formats.md; the layouts of published versions are frozen below.

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string_view>
#include <tuple>

#include "meko/asset.hpp"

namespace meko::fields {

// The values a field may hold; the validator's message follows from the bounds: "not a finite number"
// (any finite value), "must be >= lo", or "must be in [lo, hi]".
struct Range {
    double lo = std::numeric_limits<double>::lowest();
    double hi = std::numeric_limits<double>::max();
};
inline constexpr Range any_finite{};
inline constexpr Range non_negative{0.0};
inline constexpr Range unit_interval{0.0, 1.0};

// One field of Record: a member of type T.
template <class Record, class T>
struct Field {
    using record_type = Record;
    using value_type = T;
    std::string_view name;           // as the .meko.json form and error messages spell it
    T Record::*member;               // where it is
    std::string_view label;          // for people: reports, `meko inspect`, the editor
    std::string_view unit = "";      // "deg", "s", "1/s^2"; empty for counts and ratios
    Range range = any_finite;        // valid values (floating-point fields)
    std::uint16_t since_minor = 0;   // the asset minor version whose binary record added it
    std::string_view zero_text = ""; // shown instead of 0 (a value not recorded or unknown)
};

// Calls f(field) for every row of a table (a tuple of Field), in order.
template <class Table, class F>
constexpr void for_each_field(const Table& table, F&& f)
{
    std::apply([&](const auto&... field) { (f(field), ...); }, table);
}

inline constexpr auto quality_metrics_fields = std::tuple{
    Field<QualityMetrics, std::uint32_t>{"hull_particles", &QualityMetrics::hull_particles, "hull particles"},
    Field<QualityMetrics, std::uint32_t>{"added_particles", &QualityMetrics::added_particles,
                                         "added particles"},
    Field<QualityMetrics, std::uint32_t>{"hull_springs", &QualityMetrics::hull_springs, "hull springs"},
    Field<QualityMetrics, std::uint32_t>{"internal_springs", &QualityMetrics::internal_springs,
                                         "internal springs"},
    Field<QualityMetrics, std::uint32_t>{"external_springs", &QualityMetrics::external_springs,
                                         "external springs"},
    Field<QualityMetrics, std::uint32_t>{"triangles", &QualityMetrics::triangles, "triangles"},
    Field<QualityMetrics, std::int32_t>{"floppy_modes", &QualityMetrics::floppy_modes, "floppy modes"},
    Field<QualityMetrics, double>{"min_spring_angle_deg", &QualityMetrics::min_spring_angle_deg,
                                  "min spring angle", "deg"},
    Field<QualityMetrics, double>{"max_spring_angle_deg", &QualityMetrics::max_spring_angle_deg,
                                  "max spring angle", "deg"},
    Field<QualityMetrics, double>{"min_triangle_angle_deg", &QualityMetrics::min_triangle_angle_deg,
                                  "min triangle angle", "deg"},
    Field<QualityMetrics, double>{"max_triangle_angle_deg", &QualityMetrics::max_triangle_angle_deg,
                                  "max triangle angle", "deg"},
    Field<QualityMetrics, double>{"p5_min_angle_deg", &QualityMetrics::p5_min_angle_deg, "p5 min angle",
                                  "deg"},
    Field<QualityMetrics, double>{"worst_radius_edge", &QualityMetrics::worst_radius_edge,
                                  "worst radius-edge"},
    Field<QualityMetrics, double>{"stable_dt", &QualityMetrics::stable_dt, "stable dt", "s"},
    Field<QualityMetrics, double>{"build_ms", &QualityMetrics::build_ms, "build", "ms", any_finite, 0,
                                  "not recorded"},
    Field<QualityMetrics, double>{"critical_omega2", &QualityMetrics::critical_omega2, "critical omega^2",
                                  "1/s^2", any_finite, 1, "unknown"},
    Field<QualityMetrics, double>{"critical_damping", &QualityMetrics::critical_damping, "critical damping",
                                  "1/s", any_finite, 1, "unknown"},
};

inline constexpr auto body_model_fields = std::tuple{
    Field<BodyModel, double>{"pressure", &BodyModel::pressure, "pressure", "N/m", non_negative, 2},
    Field<BodyModel, double>{"shape_stiffness", &BodyModel::shape_stiffness, "shape stiffness", "",
                             unit_interval, 2},
    Field<BodyModel, double>{"shape_linear", &BodyModel::shape_linear, "shape linear", "", unit_interval, 2},
};

// The number of members of an aggregate, so that a table can be checked against its record.
namespace member_counting {
struct AnyValue {
    template <class T>
    constexpr operator T() const noexcept; // declared only: used in unevaluated braced initialisers
};
template <class Record, class... Values>
constexpr std::size_t count()
{
    if constexpr (requires { Record{Values{}..., AnyValue{}}; })
        return count<Record, Values..., AnyValue>();
    else
        return sizeof...(Values);
}
} // namespace member_counting
template <class Record>
inline constexpr std::size_t member_count = member_counting::count<Record>();

static_assert(std::tuple_size_v<decltype(quality_metrics_fields)> == member_count<QualityMetrics>,
              "every QualityMetrics member needs its row in quality_metrics_fields");
static_assert(std::tuple_size_v<decltype(body_model_fields)> == member_count<BodyModel>,
              "every BodyModel member needs its row in body_model_fields");

// The binary record of a table as a file of minor version `minor` lays it out: the fields that
// version has, in table order, each little-endian at its natural alignment (4 bytes for 32-bit
// integers, 8 for doubles; the gaps are zero), the record rounded up to 8 bytes.
template <class Table, std::size_t N = std::tuple_size_v<Table>>
struct RecordLayout {
    std::array<std::size_t, N> offset{}; // of each field; only fields present in the version count
    std::size_t bytes = 0;
};
template <class Table>
constexpr auto record_layout(const Table& table, std::uint16_t minor)
{
    RecordLayout<Table> layout;
    std::size_t end = 0;
    std::size_t k = 0;
    for_each_field(table, [&](const auto& field) {
        constexpr std::size_t size = sizeof(typename std::remove_cvref_t<decltype(field)>::value_type);
        const std::size_t at = (end + size - 1) / size * size;
        layout.offset[k++] = at;
        if (field.since_minor <= minor) end = at + size;
    });
    layout.bytes = (end + 7) / 8 * 8;
    return layout;
}

// Fields are appended, never inserted: a file of an older minor version holds a prefix of the table.
template <class Table>
constexpr bool appended_in_version_order(const Table& table)
{
    bool ordered = true;
    std::uint16_t previous = 0;
    for_each_field(table, [&](const auto& field) {
        ordered = ordered && field.since_minor >= previous && field.since_minor <= asset_minor_version;
        previous = field.since_minor;
    });
    return ordered;
}
static_assert(appended_in_version_order(quality_metrics_fields) &&
                  appended_in_version_order(body_model_fields),
              "a new field goes at the end of its table, with since_minor = asset_minor_version");

// The published layouts (docs/formats.md, "Binary form"): existing files must keep reading.
static_assert(record_layout(quality_metrics_fields, 0).bytes == 96, "QUAL of version 1.0 is 96 bytes");
static_assert(record_layout(quality_metrics_fields, 1).bytes == 112, "QUAL of version 1.1 is 112 bytes");
static_assert(record_layout(quality_metrics_fields, 2).bytes == 112, "QUAL of version 1.2 is 112 bytes");
static_assert(record_layout(quality_metrics_fields, 2).offset[7] == 32, "QUAL's reals start at byte 32");
static_assert(record_layout(body_model_fields, 2).bytes == 24, "BODY of 1.2 holds 24 bytes of fields");

} // namespace meko::fields
