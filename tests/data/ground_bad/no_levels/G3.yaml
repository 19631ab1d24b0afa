schema: runsafe-ground-class/1
id: G3
name: Test class
description: minimal valid ground-class file; the malformed corpus changes one thing each
standard: none (test data)
source: test data
status: fixture
levels: []
