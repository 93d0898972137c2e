# expect: 1:1 - the file is empty; expected a mapping
# comments only, no spec
