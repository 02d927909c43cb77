// A spiral staircase: a for loop with let() computing each step's angle and height, and a
// list comprehension giving the railing posts.
//   coons render examples/spiral_stairs.scad -o stairs.png --ssaa 2
//   coons export examples/spiral_stairs.scad -o stairs.stl

steps = 18;
rise = 1.8;        // height gained per step
turn = 25;         // degrees turned per step
radius = 12;       // length of a step from the axis
$fn = 32;

camera(eye = [55, -60, 55], center = [0, 0, steps * rise / 2], fov = 35);
light(position = [-30, -50, 80]);
light(type = "point", position = [30, 10, 20], color = "wheat", intensity = 0.4, shadows = false);

// The rail posts stand at the outer end of every third step.
posts = [for (i = [0 : 3 : steps - 1]) let (a = i * turn) [radius * cos(a), radius * sin(a), i * rise]];

color("silver") cylinder(r = 2.5, h = steps * rise + 3);  // the column
color("sienna") for (i = [0 : steps - 1]) {
  let (a = i * turn, z = i * rise)
    translate([0, 0, z]) rotate([0, 0, a])
      // Each step reaches into the column and is thicker than the rise, so that consecutive
      // steps overlap and the staircase is one solid.
      translate([0, -3, 0]) cube([radius + 1.5, 6, 1.5 * rise]);
}
color("dimgray") for (p = posts) translate(p + [0, 0, 1.5 * rise - 0.5]) cylinder(r = 0.4, h = 8);
