# Defect: the keys are written as list items ('- name: t'), so the file is a list, not a map.
# expect: error: expected a map with keys bonds, description, layers, length, moisture, name, nodes, outline, particle, found a list
# where: :4:1
- name: t
- length: 20 mm
- particle:
    radius: 0.75 mm
- outline:
    shape: circle
    diameter: 10 mm
- layers:
    - {material: tomato_bast, rings: 2}
- bonds:
    radius: 1 mm
    normal_stiffness: 1e10 N/m^3
    shear_stiffness: 7e9 N/m^3
    critical_normal_stress: 24 MPa
    critical_shear_stress: 20 MPa
