"""The robots' tasks as data: the soccer chain, the arm's letter chains and the font, and
the scenario file format. No processes, no LCM traffic."""
