# Two commands set up everything on a fresh machine: `make demo` and `make test`.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: setup demo test docs stress mutate bench lint readme-keys readme-images schema ltc clean

setup: $(STAMP)

$(STAMP): pyproject.toml scripts/ensure-gl
	./scripts/ensure-gl
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip
	$(BIN)/pip install -q -e '.[test,dask,docs]'
	$(BIN)/python -m compileall -q lighthouse  # bytecode now, even where PYTHONDONTWRITEBYTECODE is set
	touch $(STAMP)

demo: setup
	$(BIN)/lighthouse render scenes/*.yaml -o out/

# pytest, then the documentation site built strictly (make docs), then the wheel installed without
# extras into a fresh venv, every command run once outside the checkout (scripts/smoke-install,
# about 30 s; not a pytest test, so mutation runs skip it).
test: setup
	./scripts/ensure-browser
	$(BIN)/python -m pytest -q
	$(MAKE) docs
	$(BIN)/python scripts/smoke-install

# The documentation site into site/ (mkdocs.yml; 15 to 25 s here, 8 of them the gallery's renders
# of every example scene): --strict, so a broken link, anchor or image or a failed example fails it.
docs: setup
	NO_MKDOCS_2_WARNING=1 $(BIN)/mkdocs build --strict -q -d site

# The live tests 20 times in a row with every core busy (scripts/stress): flakes show here.
stress: setup
	./scripts/ensure-browser
	STRESS_PYTHON=$(BIN)/python ./scripts/stress

# Mutation runs over the code renderer and reference share (scripts/mutate; about half an hour here).
mutate: setup
	./scripts/mutate

bench: setup
	$(BIN)/python bench/run.py
	$(BIN)/python bench/watch_latency.py
	$(BIN)/python bench/screen_space.py
	$(BIN)/python bench/area_lights.py
	$(BIN)/python bench/shadows.py
	$(BIN)/python bench/cascades.py
	$(BIN)/python bench/memory.py
	$(BIN)/python bench/dask_batch.py
	$(BIN)/python bench/sequence.py
	$(BIN)/python bench/blend_order.py
	$(BIN)/lighthouse bench -o bench/results

lint: setup
	$(BIN)/ruff check lighthouse tests bench

clean:
	rm -rf $(VENV) out site

readme-keys: setup
	$(BIN)/python -c "import re, pathlib; from lighthouse.scene.keys import key_table; p = pathlib.Path('docs/scenes.md'); p.write_text(re.sub(r'(<!-- keys:start -->\n).*?(\n<!-- keys:end -->)', lambda m: m.group(1) + key_table() + m.group(2), p.read_text(), flags=re.S))"

# The linearly transformed cosines' tables of shading.area_method: ltc (scripts/ltc/fit.py; about
# 25 minutes here). The committed lighthouse/data/ltc.npz is its output; tests check its stated fit.
ltc: setup
	$(BIN)/python scripts/ltc/fit.py --out lighthouse/data/ltc.npz

# The scene file's JSON Schema for editors; a test keeps the committed copy equal to the command's output.
schema: setup
	$(BIN)/lighthouse schema -o docs/scene.schema.json

LH := $(BIN)/lighthouse
readme-images: setup
	$(LH) render scenes/*.yaml -o docs/images/
	$(LH) compare scenes/reference_sphere.yaml --vary 'objects[0].detail=6,12,24,48' \
		--vary shading.precision=face,vertex,fragment --reference analytic --diff --size 144x144 -o docs/images/sheet_precision.png
	$(LH) compare scenes/reference_sphere.yaml --vary shading.model=lambert,half-lambert,phong,blinn-phong \
		--reference analytic --size 176x176 -o docs/images/sheet_models.png
	$(LH) compare scenes/reference_sphere.yaml --set shading.model=physical --vary 'objects[0].material.metallic=0,1' \
		--vary 'objects[0].material.roughness=0.2,0.5,1' --reference analytic --size 224x224 -o docs/images/sheet_physical.png
	$(LH) compare scenes/light_point.yaml --vary 'lights[0]={type: point, position: [0.8, 1.2, 0.6], attenuation: [1, 0.2, 0.6]},{type: directional, direction: [-1, -2, -1]},{type: spot, position: [0, 3, 0], direction: [0, -1, 0]}' \
		--size 256x192 -o docs/images/sheet_lights.png
	$(BIN)/python -c "import lighthouse; lighthouse.render('scenes/reference_sphere.yaml', size=(256, 256), \
		set={'shading.model': 'phong', 'objects[0].material.shininess': 64}).save('docs/images/api_sphere.png')"
	$(LH) compare scenes/world.yaml --vary shading.space=object,world,eye,screen --set render.samples=1 \
		--baseline shading.space=eye --diff --size 240x180 -o docs/images/sheet_spaces.png
	$(LH) compare scenes/shadows.yaml --vary 'lights[1].shadow={filter: none, resolution: 128},{filter: pcf, kernel: 5, resolution: 128},true' \
		--size 240x180 -o docs/images/sheet_shadows.png
	$(LH) compare scenes/toon_sphere.yaml --vary shading.model=cel,gooch,cel-gooch,blinn-phong \
		--size 176x176 -o docs/images/sheet_npr.png
	$(LH) compare scenes/outline_hull.yaml --vary outline.method=hull,wireframe,sobel,canny \
		--size 240x180 -o docs/images/sheet_outlines.png
	$(LH) compare scenes/truck.yaml --vary shading.model=lambert,half-lambert,phong,blinn-phong,cel,gooch,cel-gooch \
		--size 240x180 -o docs/images/sheet_truck_models.png
	$(LH) compare scenes/truck.yaml --vary outline.method=hull,wireframe,sobel,canny --set shading.model=cel \
		--size 240x180 -o docs/images/sheet_truck_outlines.png
	$(LH) render scenes/world.yaml --turntable 36 --size 256x192 -o docs/images/turntable_world.gif
	$(LH) compare scenes/world.yaml --vary time=0,1,2,3 --size 192x144 -o docs/images/sheet_world_time.png
