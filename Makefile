# Two commands set up everything on a fresh machine: `make demo` and `make test`.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: setup demo test bench lint readme-keys clean

setup: $(STAMP)

$(STAMP): pyproject.toml scripts/ensure-gl
	./scripts/ensure-gl
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip
	$(BIN)/pip install -q -e '.[test]'
	touch $(STAMP)

demo: setup
	$(BIN)/lighthouse render scenes/*.yaml -o out/

test: setup
	$(BIN)/python -m pytest -q

bench: setup
	$(BIN)/python bench/run.py

lint: setup
	$(BIN)/ruff check lighthouse tests bench

clean:
	rm -rf $(VENV) out

readme-keys: setup
	$(BIN)/python -c "import re, pathlib; from lighthouse.scene.keys import key_table; p = pathlib.Path('README.md'); p.write_text(re.sub(r'(<!-- keys:start -->\n).*?(\n<!-- keys:end -->)', lambda m: m.group(1) + key_table() + m.group(2), p.read_text(), flags=re.S))"

readme-images: setup
	$(BIN)/lighthouse render scenes/*.yaml -o docs/images/
