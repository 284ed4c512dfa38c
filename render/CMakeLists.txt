# crater_render arrives with its issue
