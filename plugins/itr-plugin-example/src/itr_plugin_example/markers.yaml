# ArUco marker id (DICT_4X4_50) -> what the tagged object is.
0: {shape: square, color: red}
1: {shape: square, color: blue}
2: {shape: circle, color: red}
3: {shape: circle, color: green}
4: {shape: rectangle, color: yellow}
5: {shape: rectangle, color: blue}
6: {shape: triangle, color: purple}
7: {shape: square, color: green}
