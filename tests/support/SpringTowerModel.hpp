#pragma once
// Test support only (includes nothing from src/): the model text of a dry 60 m tower of 5000 kg/m with a
// 2e5 kg top body, in air and without gravity, on a base matrix: the shared body of the base-matrix and
// earthquake tests, which differ in the bending stiffness, the [soil] lines and the elements.
#include <string>

namespace test_models {

inline std::string spring_tower_toml(const std::string& name, const std::string& bending_stiffness,
                                     const std::string& soil_lines, int element_degree,
                                     const std::string& element_max_length) {
  return "name = \"" + name + R"("
[environment]
gravity = 0.0
sea_depth = 0.0
[tower]
length = 60.0
caisson_height = 1.2
shaft_bottom = 0.6
inner_liquid_level = 0.6
profile = [[0.0, 3.0, 2.97], [60.0, 3.0, 2.97]]
[tower.sections]
interpolation = "linear"
z = [0.0, 60.0]
mass_per_length = [5000.0, 5000.0]
bending_stiffness = [)" +
         bending_stiffness + ", " + bending_stiffness + "]\n[soil]\n" + soil_lines + R"(
[top_body]
mass = 2.0e5
[discretisation]
basis = "elements"
element_degree = )" +
         std::to_string(element_degree) + "\nelement_max_length = " + element_max_length + "\n";
}

}  // namespace test_models
