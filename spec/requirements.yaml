# steepwalk requirements. Each entry: a stable ID, the statement, its source (paper section/equation or rationale),
# the verification method, and the ctests that are its evidence. Each of those tests carries the ID as a ctest label
# (steepwalk_add_test(... REQS ...)); tests/spec/check_traceability.py (ctest `spec_traceability`) fails when a
# requirement has no evidence, names a test that does not exist, or a test names an ID defined nowhere.
# The certification report (later issue) is generated from this file.
requirements:
  - id: SW-SPEC-001
    statement: >-
      Every requirement in spec/requirements.yaml has an ID, a statement, a source, a verification method and at least
      one test; every test it names exists and carries its ID; every requirement ID a test carries is defined here.
    source: "issue 2 §1 (traceability)"
    verification: "test: tests/spec/check_traceability.py over `ctest --show-only=json-v1`"
    tests: [spec_traceability]
