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
      tc: 1.4
      falling: {coefficient: 490, exponent: -1}
      sources:
        rising: test
        tb: test
        plateau: test
        tc: test
        falling: test
    motions:
      - {label: M1, file: m1.csv, sha256: 24ef48af3bf773f35305d3ac9f6680bdf1b88a382b7dd37360677ba1d2f0f4cd}
