// Placeholder: this bridge is being written.
