# Bad case: an empty list of sections.
# expect-line: 10
# expect-key: rotor.blade.sections
analysis: eigen
omega: 10.0
rotor:
  blade:
    length: 10.0
    elements: 8
    sections: []  # <- error
