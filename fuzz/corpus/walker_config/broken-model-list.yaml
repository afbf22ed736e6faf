model: [a, b]
force_weight: .inf
