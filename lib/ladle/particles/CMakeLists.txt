# sources of ladle/particles are added here
