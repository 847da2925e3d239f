// Hex bolts with washers and nuts through a plate, from MCAD's metric_fastners.scad
// (openscad-mcad, LGPL-2.1). Millimetres, Z up; the scene scales and turns it.
use <MCAD/metric_fastners.scad>

difference() {
  translate([-30, -20, -6]) cube([60, 40, 6]);
  for (x = [-20, 0, 20], y = [-10, 10]) translate([x, y, -7]) cylinder(r = 3, h = 8, $fn = 24);
}
for (x = [-20, 0, 20], y = [-10, 10]) translate([x, y, 0]) {
  $fn = 24;
  washer(5);
  translate([0, 0, 0.5]) flat_nut(5);
  translate([0, 0, 5.5]) rotate([180, 0, 0]) bolt(5, 12);
}
