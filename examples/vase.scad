// A twisted vase as one polyhedron, built by functions and list comprehensions: a profile
// function gives the radius at each height, nested comprehensions the points and faces.
//   coons render examples/vase.scad -o vase.png --ssaa 2
//   coons export examples/vase.scad -o vase.stl
//   coons echo examples/vase.scad          (prints the point and face counts)

sides = 40;       // points around
levels = 24;      // rings up
height = 30;
twist = 3;        // degrees turned per ring

camera(eye = [45, -55, 45], center = [0, 0, height / 2 - 2], fov = 35);
light(position = [-30, -40, 70]);
light(type = "spot", position = [40, 20, 60], direction = [-40, -20, -45], color = "mistyrose",
      intensity = 0.5, shadows = false);

// The radius of the vase at height z: a bulge, a neck and a lip.
function profile(z) = 7 + 4 * sin(z * 300 / height) + (z > height - 3 ? z - (height - 3) : 0);

function ring(k) = let (z = k * height / levels, r = profile(z))
  [for (i = [0 : sides - 1]) let (a = 360 * i / sides + twist * k) [r * cos(a), r * sin(a), z]];

points = [for (k = [0 : levels]) each ring(k)];
// Faces are clockwise seen from outside, as polyhedron() wants them.
faces = concat(
  [[for (i = [0 : sides - 1]) i]],                                   // bottom
  [for (k = [0 : levels - 1], i = [0 : sides - 1])
     let (j = (i + 1) % sides)
       [k * sides + i, (k + 1) * sides + i, (k + 1) * sides + j, k * sides + j]],
  [[for (i = [sides - 1 : -1 : 0]) levels * sides + i]]);            // top

echo(points = len(points), faces = len(faces));
material("glaze", diffuse = "teal", specular = 0.8, shininess = 90) polyhedron(points, faces);
