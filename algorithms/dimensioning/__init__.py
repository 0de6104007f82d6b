"""Dimensioning (thesis chapters 9-10, Algorithm J): what to dimension and where it goes.

:mod:`.items` holds the records, :mod:`.scheme` decides what is stated (Algorithm J's
scheme over the whole model), :mod:`.placement` puts each item on its view's sheet.
"""
