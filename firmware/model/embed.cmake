# Writes a C++ file defining kDefaultModelText from the model file, at build time.
file(READ "${INPUT}" text)
set(delim "gbmodel")
file(WRITE "${OUTPUT}" "namespace glovebridge::model {\nextern const char kDefaultModelText[];\nconst char kDefaultModelText[] = R\"${delim}(${text})${delim}\";\n}\n")
