specimen: {radius: 1 mm}
