# Attachment above 1.
name broken
anxiety 0.3
acceptance 0.7
attachment 1.4
