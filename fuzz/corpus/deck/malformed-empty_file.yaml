# expect: empty_file.yaml:1:1: expected a deck (a mapping with title, pulse, solver...), found an empty file
