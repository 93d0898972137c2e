# expect: 3:1 - expected a mapping at the top level, got list
# the spec written as a list
- name: Paper footbridge, 30 m span
- bridge: {span: 30 m}
