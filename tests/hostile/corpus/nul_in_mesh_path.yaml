# expect: 2 :2:18: objects[0].mesh | must not contain a NUL character
objects: [{mesh: "a\0b.obj"}]
