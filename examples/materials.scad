// Materials and lights: a row of balls with different materials on a slab, lit by a
// directional key light, a point light and a spot light, against a dark background. A
// module takes the material's parameters, so that one module places every ball.
//   coons render examples/materials.scad -o materials.png --ssaa 3
//   coons render examples/materials.scad --lights default -o plain.png   (the default rig)
//   coons export examples/materials.scad -o materials.obj                 (.mtl: diffuse colours)

$fn = 48;
camera(eye = [0, -60, 28], center = [0, 0, 3], fov = 35);
background([0.08, 0.09, 0.12]);
light(position = [-30, -40, 60], intensity = 0.8);
light(type = "point", position = [25, -15, 12], color = "orange", intensity = 0.5, shadows = false);
light(type = "spot", position = [0, 10, 40], direction = [0, -10, -40], color = "lightblue",
      intensity = 0.6);

// name, diffuse colour, specular, shininess, opacity
finishes = [
  ["chalk", "white", 0, 1, 1],
  ["plastic", "crimson", 0.4, 30, 1],
  ["gold", "gold", 1, 120, 1],
  ["glass", [0.6, 0.8, 1], 1, 200, 0.35],
];

module ball(finish) material(finish[0], diffuse = finish[1], specular = finish[2],
                             shininess = finish[3], opacity = finish[4]) sphere(r = 5);

for (i = [0 : len(finishes) - 1]) translate([(i - 1.5) * 12, 0, 4.5]) ball(finishes[i]);
material("slate", diffuse = "slategray", specular = 0.1, shininess = 10)
  translate([0, 0, -1]) cube([56, 24, 2], center = true);
