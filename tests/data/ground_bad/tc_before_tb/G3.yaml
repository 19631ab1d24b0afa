schema: runsafe-ground-class/1
id: G3
name: Test class
description: minimal valid ground-class file; the malformed corpus changes one thing each
standard: none (test data)
source: test data
status: fixture
levels:
  - id: L1
    description: test level
    source: test data
    spectrum:
      damping: 0.05
      plateau: 350
      unit: gal
      rising: {coefficient: 744, exponent: 0.44}
      tb: 0.18
      tc: 0.1
      falling: {coefficient: 490, exponent: -1}
      sources:
        rising: test
        tb: test
        plateau: test
        tc: test
        falling: test
    motions:
      - {label: M1, file: m1.csv, sha256: ce66ff7aee0d591178992bee2bf41eaae9d934c22503de6c873da0d61f89f139}
