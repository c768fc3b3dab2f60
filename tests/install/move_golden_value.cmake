# cmake -P script: copies the golden IN to OUT with the x of frame 12's first
# sample replaced by 5 (the ball is about 2 units across), a surface that moved.
file(READ ${IN} text)
string(REGEX REPLACE "(# frame 12\nx,y,z,nx,ny,nz\n)[^,\n]+," "\\15," moved "${text}")
if(moved STREQUAL text)
  message(FATAL_ERROR "frame 12 not found in ${IN}")
endif()
file(WRITE ${OUT} "${moved}")
