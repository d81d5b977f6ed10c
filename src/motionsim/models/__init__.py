"""One module per physical system: its parameters, forces, events and classic variant."""
