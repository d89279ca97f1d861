# Bad case: a list where the rotor map is expected.
# expect-line: 5
# expect-key: rotor
analysis: eigen
rotor: [1, 2]  # <- error
