# Command-line and on-robot executables (installed by the build; under
# scikit-build-core they land in the virtual environment's bin/).
