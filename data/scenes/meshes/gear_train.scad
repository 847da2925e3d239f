// Two meshing spur gears and a third on the same shaft, from MCAD's involute_gears.scad
// (openscad-mcad, LGPL-2.1). Millimetres, Z up; the scene scales and turns it.
use <MCAD/involute_gears.scad>

module spur(teeth, hub) {
  gear(number_of_teeth = teeth, circular_pitch = 300, gear_thickness = 6, rim_thickness = 8,
       rim_width = 4, hub_thickness = hub, hub_diameter = 16, bore_diameter = 6, circles = 5,
       $fn = 48);
}

spur(24, 12);
translate([24 * 300 / 360 + 12 * 300 / 360, 0, 0]) rotate([0, 0, 7.5]) spur(12, 14);
translate([0, 0, 8]) spur(10, 12);
