# error: albedo_without_uvs.yaml:3:60: objects[0].material.albedo_map: tri: its mesh 'data/tri.stl' has no UVs to sample an albedo map with
objects:
  - {name: tri, mesh: data/tri.stl, material: {albedo_map: data/checker.png}}
