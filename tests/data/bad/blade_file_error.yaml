# Bad case: an error inside a separate blade file.
# expect-file: blade_negative_ea.yaml
# expect-line: 6
# expect-key: blade.sections[0].EA
analysis: eigen
rotor:
  blade: include/blade_negative_ea.yaml
