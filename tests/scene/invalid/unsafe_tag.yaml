# error: unsafe_tag.yaml:2:10: objects: unsupported YAML tag tag:yaml.org,2002:python/object:os.system (only plain mappings, lists and scalars)
objects: !!python/object:os.system [{mesh: sphere}]
