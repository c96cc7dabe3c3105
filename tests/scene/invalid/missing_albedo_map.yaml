# error: missing_albedo_map.yaml:3:42: objects[0].material.albedo_map: image not found: data/missing.png
objects:
  - {mesh: plane, material: {albedo_map: data/missing.png}}
