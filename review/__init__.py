"""The review panel: a widget-free review session (:mod:`.session`), the dock that shows it
(:mod:`.panel`) and the plain words for every review reason (:mod:`.reasons`)."""
