# Python tests: the CLI and the integration tests (sim and runtime as processes over LCM,
# each in a private network namespace that the test creates).
.PHONY: test-python test-layers
test-python: all
	$(VENV)/bin/python -m pytest -q test/python test/integration

# The toolchain's layers (offline/.importlinter): an upward import fails the tests.
test-layers: $(DEPS_STAMP)
	@cd offline && ../$(VENV)/bin/lint-imports --no-cache
