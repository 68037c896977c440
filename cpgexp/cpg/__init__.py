"""Central pattern generators: pure numpy, vectorised over oscillators."""
