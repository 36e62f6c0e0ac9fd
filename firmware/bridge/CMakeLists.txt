# the bridge program (glovebridge)
