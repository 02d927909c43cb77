// An H-tree: a recursive module puts a bar, a post at each of its ends and, on each post, a
// copy of itself turned a quarter, shrunk by 1/sqrt(2) and one level shallower, until the
// level runs out. The depth is a parameter you can set from the command line.
//   coons render examples/htree.scad -o htree.png --ssaa 2
//   coons render examples/htree.scad -D levels=2 -o htree2.png
//   coons export examples/htree.scad -o htree.stl

levels = 4;       // levels of branching above the first bar
first = 40;       // length of the first bar
rise = 5;         // height of each post

camera(eye = [55, -65, 60], center = [0, 0, 10], fov = 40);
light(position = [-40, -60, 90], intensity = 0.9);
light(position = [60, 30, 10], color = "lightcyan", intensity = 0.3, shadows = false);
background("lavender");

module htree(length, w, level) {
  translate([-length / 2, -w / 2, 0]) cube([length, w, w]);  // the bar, along x
  if (level > 0)
    for (side = [-1, 1])
      translate([side * length / 2, 0, 0]) {
        // The post ends inside the next bar, so that the parts overlap and join.
        translate([-w / 2, -w / 2, 0]) cube([w, w, rise + 0.4 * w]);
        translate([0, 0, rise]) rotate([0, 0, 90]) htree(length / sqrt(2), 0.8 * w, level - 1);
      }
}

color("saddlebrown") htree(first, 3, levels);
color("olivedrab") translate([-30, -30, -1]) cube([60, 60, 1]);
