// Curves as values and the surfaces made from them: a ring (a circle profile turned by lathe,
// an exact rational surface), a pearl on it (a semicircle profile turned by lathe: the exact
// sphere) and a wire coiled around it (a tube along a Catmull-Rom path, capped at both ends).
//   coons render examples/curves.scad -o curves.png --ssaa 2
//   coons info examples/curves.scad        (measures, then each patch network's continuity)
//   coons echo examples/curves.scad        (prints the curve values)

$tol = 0.004;   // chordal tolerance, relative to each surface's size

camera(eye = [14, -16, 12], center = [0, 0, 1], fov = 35);
light(position = [-20, -30, 40]);

k = sqrt(0.5);  // the weight of a quarter circle's middle control point
// The full circle of radius r about [cx, cz] in the [r, z] plane, as nine rational control
// points (four quarter arcs).
function circle(cx, cz, r) = nurbs(
  [[cx + r, cz], [cx + r, cz + r], [cx, cz + r], [cx - r, cz + r], [cx - r, cz],
   [cx - r, cz - r], [cx, cz - r], [cx + r, cz - r], [cx + r, cz]],
  [1, k, 1, k, 1, k, 1, k, 1], 2, [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4]);

ring = circle(5, 0, 0.8);
semicircle = nurbs([[0, -1.2], [1.2, -1.2], [1.2, 0], [1.2, 1.2], [0, 1.2]], [1, k, 1, k, 1], 2,
                   [0, 0, 0, 0.5, 0.5, 1, 1, 1]);
echo(ring = ring);

// The wire: eight turns around the ring's core along 300 degrees of it, through points the
// spline interpolates (the first and last only shape the end tangents), sunk into the ring.
turns = 8;
steps = 96;
coil = catmull_rom([for (i = [-1 : steps + 1]) let (a = 30 + 300 * i / steps,
                     b = turns * 360 * i / steps)
                      [(5 + cos(b)) * cos(a), (5 + cos(b)) * sin(a), sin(b)]]);

union() {
  color("gold") lathe(ring);
  color("white") translate([5, 0, 1.5]) lathe(semicircle);
  color("silver") tube(coil, r = 0.25);
}
