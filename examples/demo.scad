// Coons demo: the classic CSG example, written with modules and a loop and lit by its own
// camera and lights. A cube intersected with a sphere, drilled along all three axes, stands
// on a plate.
//   coons render examples/demo.scad -o out/demo.png
//   coons export examples/demo.scad -o out/demo.obj
//   coons dump examples/demo.scad         (the evaluated tree, as OpenSCAD's .csg)

size = 20;    // edge of the cube
ball = 13.5;  // radius of the sphere it is cut to
bore = 6;     // radius of the three bores

camera(eye = [58, -72, 50], center = [0, 0, -3], fov = 30);
light(position = [-10, -60, 90], intensity = 0.85);  // key light, from the upper left
light(position = [80, 0, 12], color = [0.85, 0.9, 1], intensity = 0.3, shadows = false);

// A bore through the part, along the axis `turn` rotates z onto.
module bore(turn) rotate(turn) cylinder(h = 1.5 * size, r = bore, center = true, $fn = 48);

module drilled_part() {
  difference() {
    intersection() {
      cube(size, center = true);
      sphere(r = ball, $fn = 64);
    }
    for (turn = [[0, 0, 0], [90, 0, 0], [0, 90, 0]]) bore(turn);
  }
}

material("copper", diffuse = [0.85, 0.33, 0.18], specular = 0.5, shininess = 60) drilled_part();
color("steelblue") translate([0, 0, -12]) cube([36, 36, 2], center = true);
