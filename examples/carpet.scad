// A Sierpinski carpet: a recursive function returns the holes as a list (a comprehension over
// two variables with `each`), a tail-recursive function adds up their area, and one
// difference() drills them all.
//   coons render examples/carpet.scad -o carpet.png --ssaa 2
//   coons echo examples/carpet.scad        (prints the hole count and the area left)
//   coons export examples/carpet.scad -D level=2 -o carpet.stl

level = 3;     // recursion depth
size = 27;     // side of the plate (3^level keeps the holes on a unit grid)

camera(eye = [20, -30, 38], center = [size / 2, size / 2, 0], fov = 40);
light(position = [-20, -30, 60]);
light(position = [60, 40, 20], intensity = 0.3, shadows = false);

// The holes of a carpet of `level` levels on the square at `origin` with side `s`:
// [corner, side] pairs, the middle ninth first, then the holes of the eight other ninths.
function holes(level, origin = [0, 0], s = size) =
  level == 0 ? [] :
  let (t = s / 3)
  concat([[origin + [t, t], t]],
         [for (i = [0 : 2], j = [0 : 2]) if (i != 1 || j != 1) each holes(level - 1, origin + [i, j] * t, t)]);

// Tail recursion: the sum of the holes' areas.
function area(list, i = 0, sum = 0) =
  i == len(list) ? sum : area(list, i + 1, sum + list[i][1] * list[i][1]);

cut = holes(level);
echo(holes = len(cut), area_left = size * size - area(cut));

color("firebrick") difference() {
  cube([size, size, 2]);
  for (h = cut) translate([h[0].x, h[0].y, -1]) cube([h[1], h[1], 4]);
}
