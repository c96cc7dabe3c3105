"""The exact reference, a package of its own: every image the renderer draws has its answer here,
by ray casting (rays.py) with the formulas' own closed forms (area.py for rect and disk lights,
area_specular.py for their specular by quadrature), over the scene's resolution (scene.py) and
triangle meshes where a file gives them (mesh.py). It imports NumPy and the resolved scene's
names, never the renderer's code: the two share only what a scene says.
"""
