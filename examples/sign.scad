// A door sign: two lines of text() extruded out of a plate with a raised rim.
//   coons render examples/sign.scad -o sign.png --ssaa 2
//   coons export examples/sign.scad -o sign.stl
//   coons dump examples/sign.scad

title = "COONS";
subtitle = "Geometry Lab 2.15";
w = 90;        // plate width
h = 44;        // plate height
thick = 3;     // plate thickness
relief = 1.5;  // height of the letters and the rim above the plate
rim = 2;       // rim width
$fn = 32;

camera(eye = [20, -90, 110], center = [0, 0, 0], fov = 40);
light(position = [-60, -80, 120], intensity = 0.9);
background("#e8e4dc");

module plate() {
  translate([-w / 2, -h / 2, 0]) cube([w, h, thick]);
  // The rim: the plate's outline, `rim` wide, raised by `relief`.
  difference() {
    translate([-w / 2, -h / 2, thick - 0.5]) cube([w, h, relief + 0.5]);
    translate([-w / 2 + rim, -h / 2 + rim, thick - 1]) cube([w - 2 * rim, h - 2 * rim, relief + 2]);
  }
}

// Letters start half a unit inside the plate, so that the union has no coplanar contact.
module raised(z = thick - 0.5) {
  translate([0, 0, z]) linear_extrude(relief + 0.5) children();
}

color("slategray") plate();
color("ivory") {
  raised() translate([0, 4]) text(title, size = 14, font = "Liberation Sans:style=Bold",
                                  halign = "center", valign = "bottom");
  raised() translate([0, -3]) text(subtitle, size = 6, halign = "center", valign = "top");
}
