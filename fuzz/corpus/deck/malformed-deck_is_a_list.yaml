# expect: deck_is_a_list.yaml:1:1: expected a deck (a mapping with title, pulse, solver...), found something else
- title: x
- solver: y
