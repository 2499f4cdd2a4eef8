# sources of ladle/physics are added here
