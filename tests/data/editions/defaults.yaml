# TEST FIXTURE defaults
schema: runsafe-defaults/1
default_edition: fixture-si-envelope
default_level: L1
