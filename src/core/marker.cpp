#include <papilio/core/marker.hpp>

#include <array>
#include <utility>

#include <papilio/core/name_table.hpp>

namespace papilio {
namespace {

constexpr std::array<std::pair<Role, std::string_view>, 8> k_role_names{{
    {Role::other, "other"},
    {Role::thorax, "thorax"},
    {Role::right_wing, "right_wing"},
    {Role::left_wing, "left_wing"},
    {Role::right_wing_dorsal, "right_wing_dorsal"},
    {Role::right_wing_ventral, "right_wing_ventral"},
    {Role::left_wing_dorsal, "left_wing_dorsal"},
    {Role::left_wing_ventral, "left_wing_ventral"},
}};

constexpr std::array<std::pair<FillMethod, std::string_view>, k_fill_method_count> k_fill_names{{
    {FillMethod::measured, "measured"},
    {FillMethod::missing, "missing"},
    {FillMethod::spline, "spline"},
    {FillMethod::symmetry, "symmetry"},
    {FillMethod::extrapolated, "extrapolated"},
    {FillMethod::dorsal_ventral, "dorsal_ventral"},
    {FillMethod::dorsal_only, "dorsal_only"},
    {FillMethod::ventral_only, "ventral_only"},
    {FillMethod::xgboost, "xgboost"},
    {FillMethod::model, "model"},
    {FillMethod::solved, "solved"},
}};

}  // namespace

std::string_view to_string(Role role) { return name_of(k_role_names, role); }
std::optional<Role> role_from_string(std::string_view name) { return key_of(k_role_names, name); }
std::string_view to_string(FillMethod method) { return name_of(k_fill_names, method); }
std::optional<FillMethod> fill_method_from_string(std::string_view name) {
  // "unfilled" is accepted as a synonym of "missing" (the issue tracker's word for it).
  if (name == "unfilled") return FillMethod::missing;
  return key_of(k_fill_names, name);
}

}  // namespace papilio
