# Defect: the whole file is one plain value, not a map of keys.
# expect: error: expected a map with keys bonds, description, layers, length, moisture, name, nodes, outline, particle, found 'a tomato stalk, 20 mm long'
# where: :4:1
a tomato stalk, 20 mm long
