#include "metric_rows.hpp"

#include <nlohmann/json.hpp>

#include <type_traits>

#include "meko/internal/asset_fields.hpp"
#include "table.hpp"

namespace meko::cli {
namespace {

template <class T>
std::string rounded_text(T v)
{
    if constexpr (std::is_floating_point_v<T>)
        return format_number(v, 4);
    else
        return std::to_string(v);
}

template <class T>
std::string exact_text(T v)
{
    if constexpr (std::is_floating_point_v<T>)
        return nlohmann::json(v).dump();
    else
        return std::to_string(v);
}

template <class Field>
MetricRow row(const Field& field)
{
    const auto member = field.member;
    const std::string zero(field.zero_text);
    std::string label(field.label);
    if (!field.unit.empty()) label += " (" + std::string(field.unit) + ")";
    return {std::string(field.name), label,
            [member, zero](const QualityMetrics& m) {
                return m.*member == 0 && !zero.empty() ? zero : rounded_text(m.*member);
            },
            [member](const QualityMetrics& m) { return exact_text(m.*member); }};
}

} // namespace

const std::vector<MetricRow>& metric_rows()
{
    static const std::vector<MetricRow> rows = [] {
        std::vector<MetricRow> all;
        fields::for_each_field(fields::quality_metrics_fields,
                               [&](const auto& field) { all.push_back(row(field)); });
        return all;
    }();
    return rows;
}

} // namespace meko::cli
