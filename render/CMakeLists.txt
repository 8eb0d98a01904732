# render: off-screen OSMesa rendering and ffmpeg video encoding.
