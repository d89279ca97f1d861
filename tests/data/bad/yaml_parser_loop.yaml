# Bad case: a ',' where the document starts. yaml-cpp 0.7 emits empty nodes there without
# end (found by fuzzing: the reader hung); the reader stops it as a YAML syntax error.
# expect-line: 4
, analysis: eigen
omega: 10.0
