// A threaded rod with a hex head and a washer: linear_extrude with twist turns an off-centre
// circle into a helical thread, rotate_extrude turns a rectangle into the washer.
//   coons render examples/threaded_rod.scad -o threaded_rod.png --ssaa 2
//   coons export examples/threaded_rod.scad -o threaded_rod.stl

length = 24;  // threaded length
pitch = 3;    // rise per turn
r = 4;        // thread radius
offset = 0.7; // how far the section's centre is off the axis: the thread depth

camera(eye = [40, -50, 30], center = [0, 0, length / 2 + 2], fov = 35);
light(position = [-30, -40, 70]);

// One turn per pitch. A positive twist turns clockwise seen from above, so a right-hand
// thread (counter-clockwise going up) has a negative one. The slice count comes from $fa/$fs
// as in OpenSCAD.
color("silver") linear_extrude(height = length, twist = -360 * length / pitch)
  translate([offset, 0]) circle(r = r, $fn = 24);

// The hex head.
color("slategray") translate([0, 0, length]) cylinder(h = 4, r = 7, $fn = 6);

// A washer under the head, clear of the thread.
color("goldenrod") translate([0, 0, length - 1.5])
  rotate_extrude($fn = 48) translate([r + offset + 0.5, 0]) square([3, 1.5]);
